// SPDX-License-Identifier: MIT
#include "plant/aircraft_plant.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace fdisim::plant {
namespace {

[[noreturn]] void fail(const std::string& field, const std::string& expected,
                       const std::string& found) {
  throw std::invalid_argument("plant." + field + " must be " + expected + ", found " + found);
}

template <class T>
std::string str(const T& value) {
  std::ostringstream s;
  s << value;
  return s.str();
}

bool all_finite(const Eigen::Vector3d& v) { return v.allFinite(); }

void validate(const AircraftPlant::Params& p) {
  const int n = static_cast<int>(p.aircraft.surfaces.size());
  if (p.dt_ns <= 0) fail("dt_ns", "> 0", str(p.dt_ns));
  if (p.substeps < 1) fail("substeps", ">= 1", str(p.substeps));
  if (p.initial_deflection_rad.size() != n) {
    fail("initial_deflection_rad", "of size " + str(n) + " (one per surface)",
         "size " + str(p.initial_deflection_rad.size()));
  }
  for (int i = 0; i < n; ++i) {
    const SurfaceParams& s = p.aircraft.surfaces[static_cast<std::size_t>(i)];
    const double d = p.initial_deflection_rad[i];
    if (!(d >= s.min_rad && d <= s.max_rad)) {
      fail("initial_deflection_rad[" + str(i) + "] (" + s.name + ")",
           "within [" + str(s.min_rad) + ", " + str(s.max_rad) + "] rad", str(d));
    }
  }
  if (!(p.initial_throttle >= 0.0 && p.initial_throttle <= 1.0)) {
    fail("initial_throttle", "within [0, 1]", str(p.initial_throttle));
  }
  const RigidBodyState& x = p.initial_state;
  if (!all_finite(x.position_N_m)) fail("initial_state.position_N_m", "finite", "non-finite");
  if (!all_finite(x.velocity_B_mps)) fail("initial_state.velocity_B_mps", "finite", "non-finite");
  if (!all_finite(x.omega_B_radps)) fail("initial_state.omega_B_radps", "finite", "non-finite");
  const double qn = x.q_NB.norm();
  if (!(std::abs(qn - 1.0) <= 1e-6))
    fail("initial_state.q_NB", "a unit quaternion", "norm " + str(qn));
  if (!all_finite(p.wind_N_mps)) fail("wind_N_mps", "finite", "non-finite");
  for (std::size_t i = 0; i < p.faults.size(); ++i) {
    const StuckSurfaceFault& f = p.faults[i];
    const std::string field = "faults[" + str(i) + "]";
    if (f.surface < 0 || f.surface >= n) {
      fail(field + ".surface", "an index in [0, " + str(n) + ")", str(f.surface));
    }
    if (!std::isfinite(f.angle_rad)) fail(field + ".angle_rad", "finite", str(f.angle_rad));
    if (f.start_step < 0) fail(field + ".start_step", ">= 0", str(f.start_step));
    if (f.end_step <= f.start_step) {
      fail(field + ".end_step", "> start_step (" + str(f.start_step) + ")", str(f.end_step));
    }
  }
}

AircraftPlant::Params validated(AircraftPlant::Params p) {
  p.aircraft.validate();
  validate(p);
  return p;
}

std::uint32_t stuck_mask_at(const std::vector<StuckSurfaceFault>& faults, std::int64_t k) {
  std::uint32_t mask = 0;
  for (const StuckSurfaceFault& f : faults) {
    if (f.active_at(k)) mask |= 1u << f.surface;
  }
  return mask;
}

void hold_stuck_surfaces(const std::vector<StuckSurfaceFault>& faults, std::int64_t k,
                         std::vector<Actuator>& actuators) {
  for (const StuckSurfaceFault& f : faults) {
    if (f.active_at(k)) actuators[static_cast<std::size_t>(f.surface)].set_position(f.angle_rad);
  }
}

/// Air data, specific force and attitude of `out.state` with the controls at that instant.
void fill_derived_outputs(const AircraftModel& model, const Eigen::Vector3d& wind_N_mps,
                          AircraftPlant::Output& out) {
  ControlState u;
  u.deflection_rad = out.deflection_rad;
  u.throttle = out.throttle;
  out.air = model.air_data(out.state, wind_N_mps);
  out.specific_force_B_mps2 = model.specific_force_B(model.forces_moments(out.state, u, out.air));
  out.euler_rad = euler_321_rad(out.state.q_NB);
}

}  // namespace

AircraftPlant::AircraftPlant(Params params)
    : params_(validated(std::move(params))), model_(params_.aircraft) {
  params_.initial_state.q_NB.normalize();
  const double dt_s = static_cast<double>(params_.dt_ns) * 1e-9;
  const int n = static_cast<int>(params_.aircraft.surfaces.size());
  actuators_.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    actuators_.emplace_back(params_.aircraft.surfaces[static_cast<std::size_t>(i)], dt_s,
                            params_.initial_deflection_rad[i]);
  }
  throttle_lag_gain_ = 1.0 - std::exp(-dt_s / params_.aircraft.thrust.time_constant_s);

  // A fault active from step 0 already holds its surface in the initial condition.
  hold_stuck_surfaces(params_.faults, 0, actuators_);
  out_.step = 0;
  out_.state = params_.initial_state;
  out_.deflection_rad.resize(n);
  for (int i = 0; i < n; ++i) {
    out_.deflection_rad[i] = actuators_[static_cast<std::size_t>(i)].position();
  }
  out_.throttle = params_.initial_throttle;
  out_.stuck_mask = stuck_mask_at(params_.faults, 0);
  fill_derived_outputs(model_, params_.wind_N_mps, out_);
}

const AircraftPlant::Output& AircraftPlant::step(std::int64_t k, const Input& in) {
  if (k != out_.step + 1) {
    throw std::logic_error("AircraftPlant::step: expected step " + str(out_.step + 1) + ", got " +
                           str(k));
  }
  const int n = static_cast<int>(actuators_.size());
  if (in.command_rad.size() != n) {
    throw std::logic_error("AircraftPlant::step: command_rad has " + str(in.command_rad.size()) +
                           " entries, the aircraft " + str(n) + " surfaces");
  }

  // Actuators: positions at t_k from the commands held over [t_{k-1}, t_k).
  const SurfaceVector deflection_prev = out_.deflection_rad;
  const double throttle_prev = out_.throttle;
  const std::uint32_t stuck_mask = stuck_mask_at(params_.faults, k);
  for (int i = 0; i < n; ++i) {
    if (!((stuck_mask >> i) & 1u)) actuators_[static_cast<std::size_t>(i)].step(in.command_rad[i]);
  }
  hold_stuck_surfaces(params_.faults, k, actuators_);
  SurfaceVector deflection(n);
  for (int i = 0; i < n; ++i) deflection[i] = actuators_[static_cast<std::size_t>(i)].position();

  double throttle = throttle_prev;
  if (std::isfinite(in.throttle_cmd)) {
    // Same exact ZOH lag as the surfaces, on the command clamped to its range.
    const double cmd = std::clamp(in.throttle_cmd, 0.0, 1.0);
    throttle = std::clamp(throttle_prev + throttle_lag_gain_ * (cmd - throttle_prev), 0.0, 1.0);
  }

  // Rigid body from t_{k-1} to t_k, controls linear in time across the base step.
  const int m = params_.substeps;
  const double h_s = static_cast<double>(params_.dt_ns) * 1e-9 / m;
  ControlState u;
  u.deflection_rad.resize(n);
  int j = 0;
  auto f = [&](const RigidBodyState& x, double tau) {
    const double t = (j + tau) / m;
    u.deflection_rad = (1.0 - t) * deflection_prev + t * deflection;
    u.throttle = (1.0 - t) * throttle_prev + t * throttle;
    return model_.derivative(x, u, params_.wind_N_mps);
  };
  RigidBodyState x = out_.state;
  for (j = 0; j < m; ++j) x = rk4_step(x, h_s, f);

  out_.step = k;
  out_.state = x;
  out_.deflection_rad = deflection;
  out_.throttle = throttle;
  out_.stuck_mask = stuck_mask;
  fill_derived_outputs(model_, params_.wind_N_mps, out_);
  return out_;
}

}  // namespace fdisim::plant
