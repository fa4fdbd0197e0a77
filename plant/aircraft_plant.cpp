// SPDX-License-Identifier: MIT
#include "plant/aircraft_plant.h"

#include <algorithm>
#include <array>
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
    const model::SurfaceParams& s = p.aircraft.surfaces[static_cast<std::size_t>(i)];
    const double d = p.initial_deflection_rad[i];
    if (!(d >= s.min_rad && d <= s.max_rad)) {
      fail("initial_deflection_rad[" + str(i) + "] (" + s.name + ")",
           "within [" + str(s.min_rad) + ", " + str(s.max_rad) + "] rad", str(d));
    }
  }
  if (!(p.initial_throttle >= 0.0 && p.initial_throttle <= 1.0)) {
    fail("initial_throttle", "within [0, 1]", str(p.initial_throttle));
  }
  const model::RigidBodyState& x = p.initial_state;
  if (!all_finite(x.position_N_m)) fail("initial_state.position_N_m", "finite", "non-finite");
  if (!all_finite(x.velocity_B_mps)) fail("initial_state.velocity_B_mps", "finite", "non-finite");
  if (!all_finite(x.omega_B_radps)) fail("initial_state.omega_B_radps", "finite", "non-finite");
  const double qn = x.q_NB.norm();
  if (!(std::abs(qn - 1.0) <= 1e-6))
    fail("initial_state.q_NB", "a unit quaternion", "norm " + str(qn));
  if (p.wind && p.wind->dt_ns != p.dt_ns) {
    fail("wind.dt_ns", "equal to dt_ns (" + str(p.dt_ns) + ")", str(p.wind->dt_ns));
  }
  for (std::size_t i = 0; i < p.faults.size(); ++i) {
    const SurfaceFault& f = p.faults[i];
    const std::string field = "faults[" + str(i) + "]";
    if (f.surface < 0 || f.surface >= n) {
      fail(field + ".surface", "an index in [0, " + str(n) + ")", str(f.surface));
    }
    if (f.start_step < 0) fail(field + ".start_step", ">= 0", str(f.start_step));
    if (f.end_step <= f.start_step) {
      fail(field + ".end_step", "> start_step (" + str(f.start_step) + ")", str(f.end_step));
    }
    switch (f.kind) {
      case SurfaceFaultKind::stuck:
        if (!std::isfinite(f.angle_rad)) fail(field + ".angle_rad", "finite", str(f.angle_rad));
        break;
      case SurfaceFaultKind::loss_of_effectiveness:
        if (!(f.factor >= 0.0 && f.factor < 1.0)) {
          fail(field + ".factor", "in [0, 1)", str(f.factor));
        }
        break;
      case SurfaceFaultKind::oscillating:
        if (!(f.amplitude_rad >= 0.0 && std::isfinite(f.amplitude_rad))) {
          fail(field + ".amplitude_rad", "finite and >= 0", str(f.amplitude_rad));
        }
        if (!std::isfinite(f.offset_rad)) fail(field + ".offset_rad", "finite", str(f.offset_rad));
        if (f.period_ns <= 0) fail(field + ".period_ns", "> 0", str(f.period_ns));
        break;
      case SurfaceFaultKind::lock_in_place:
      case SurfaceFaultKind::floating:
      case SurfaceFaultKind::hard_over:
        break;
      case SurfaceFaultKind::none:
      default:
        fail(field + ".kind", "a fault kind", "none");
    }
    // Two faults governing one surface at once would contradict each other.
    for (std::size_t j = 0; j < i; ++j) {
      const SurfaceFault& g = p.faults[j];
      if (g.surface == f.surface && f.start_step < g.end_step && g.start_step < f.end_step) {
        fail(field, "not overlapping faults[" + str(j) + "] on the same surface",
             "steps [" + str(f.start_step) + ", " + str(f.end_step) + ") and [" +
                 str(g.start_step) + ", " + str(g.end_step) + ")");
      }
    }
  }
}

AircraftPlant::Params validated(AircraftPlant::Params p) {
  p.aircraft.validate();
  validate(p);
  return p;
}

/// The fault governing each surface at step k, or nullptr (validate() refuses overlaps).
using ActiveFaults = std::array<const SurfaceFault*, model::kMaxSurfaces>;

ActiveFaults active_faults(const std::vector<SurfaceFault>& faults, std::int64_t k) {
  ActiveFaults active{};
  for (const SurfaceFault& f : faults) {
    if (f.active_at(k)) active[static_cast<std::size_t>(f.surface)] = &f;
  }
  return active;
}

/// Rupp sec. 4.3: time-varying stuck position u_bar(t), t = (k - start_step) dt taken from
/// integers (phase in ns modulo the period), so that nothing accumulates.
double oscillating_position_rad(const SurfaceFault& f, std::int64_t k, std::int64_t dt_ns) {
  const std::int64_t phase_ns = ((k - f.start_step) * dt_ns) % f.period_ns;
  if (f.waveform == Waveform::square) {
    // High for the first half period, low for the second.
    return f.offset_rad + (2 * phase_ns < f.period_ns ? f.amplitude_rad : -f.amplitude_rad);
  }
  constexpr double kTwoPi = 6.28318530717958647692;
  const double cycles = static_cast<double>(phase_ns) / static_cast<double>(f.period_ns);
  return f.offset_rad + f.amplitude_rad * std::sin(kTwoPi * cycles);
}

/// The kinds that set the position outright (u_bar of Rupp Eq. 4.1 known at step k), also in
/// the initial condition; the other kinds leave the actuator alone here.
void force_position(const SurfaceFault& f, std::int64_t k, std::int64_t dt_ns, Actuator& actuator) {
  if (f.kind == SurfaceFaultKind::stuck) {
    actuator.set_position(f.angle_rad);  // Rupp Eq. 2.2, u_j = u_bar_j
  } else if (f.kind == SurfaceFaultKind::oscillating) {
    actuator.set_position(oscillating_position_rad(f, k, dt_ns));
  }
}

/// Aerodynamic multiplier of a surface under fault f (ControlState::effectiveness).
double effectiveness_of(const SurfaceFault* f) {
  if (f == nullptr) return 1.0;
  if (f->kind == SurfaceFaultKind::floating) return 0.0;
  if (f->kind == SurfaceFaultKind::loss_of_effectiveness) return f->factor;
  return 1.0;
}

void fill_fault_truth(const ActiveFaults& active, int n, AircraftPlant::Output& out) {
  out.stuck_mask = 0;
  out.fault_kind.fill(SurfaceFaultKind::none);
  out.effectiveness.resize(n);
  for (int i = 0; i < n; ++i) {
    const SurfaceFault* f = active[static_cast<std::size_t>(i)];
    out.effectiveness[i] = effectiveness_of(f);
    if (f == nullptr) continue;
    out.stuck_mask |= 1u << i;
    out.fault_kind[static_cast<std::size_t>(i)] = f->kind;
  }
}

/// Air data, specific force and attitude of `out.state` with the controls at that instant.
void fill_derived_outputs(const model::AircraftModel& model, AircraftPlant::Output& out) {
  model::ControlState u;
  u.deflection_rad = out.deflection_rad;
  u.throttle = out.throttle;
  u.effectiveness = out.effectiveness;
  out.air = model.air_data(out.state, out.wind.wind_N_mps);
  out.specific_force_B_mps2 = model.specific_force_B(
      model.forces_moments(out.state, u, out.air, out.wind.turbulence_rates_B_radps));
  out.euler_rad = model::euler_321_rad(out.state.q_NB);
}

}  // namespace

AircraftPlant::AircraftPlant(Params params)
    : params_(validated(std::move(params))), model_(params_.aircraft) {
  params_.initial_state.q_NB.normalize();
  if (params_.wind) wind_ = std::make_unique<model::WindModel>(*params_.wind);
  const double dt_s = static_cast<double>(params_.dt_ns) * 1e-9;
  const int n = static_cast<int>(params_.aircraft.surfaces.size());
  actuators_.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    actuators_.emplace_back(params_.aircraft.surfaces[static_cast<std::size_t>(i)], dt_s,
                            params_.initial_deflection_rad[i]);
  }
  throttle_lag_gain_ = 1.0 - std::exp(-dt_s / params_.aircraft.thrust.time_constant_s);
  dt_s_ = dt_s;

  // A stuck or oscillating fault active from step 0 already sets the initial position; the
  // other kinds start moving (or not) over step 1.
  const ActiveFaults active = active_faults(params_.faults, 0);
  for (int i = 0; i < n; ++i) {
    const std::size_t si = static_cast<std::size_t>(i);
    if (active[si] != nullptr) force_position(*active[si], 0, params_.dt_ns, actuators_[si]);
  }
  out_.step = 0;
  out_.state = params_.initial_state;
  out_.deflection_rad.resize(n);
  for (int i = 0; i < n; ++i) {
    out_.deflection_rad[i] = actuators_[static_cast<std::size_t>(i)].position();
  }
  out_.throttle = params_.initial_throttle;
  fill_fault_truth(active, n, out_);
  // The initial air data need the initial air speed, so step 0's wind comes from the
  // still-air airspeed of the initial state.
  if (wind_) {
    const model::AirData still = model_.air_data(out_.state, Eigen::Vector3d::Zero());
    out_.wind = wind_->step(0, -out_.state.position_N_m.z(), still.airspeed_mps, out_.state.q_NB);
  }
  fill_derived_outputs(model_, out_);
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
  const model::SurfaceVector deflection_prev = out_.deflection_rad;
  const double throttle_prev = out_.throttle;
  const ActiveFaults active = active_faults(params_.faults, k);
  for (int i = 0; i < n; ++i) {
    const std::size_t si = static_cast<std::size_t>(i);
    Actuator& actuator = actuators_[si];
    const SurfaceFault* fault = active[si];
    if (fault == nullptr) {
      actuator.step(in.command_rad[i]);
      continue;
    }
    switch (fault->kind) {
      case SurfaceFaultKind::loss_of_effectiveness:
        actuator.step(in.command_rad[i]);  // moves as commanded, weaker (effectiveness)
        break;
      case SurfaceFaultKind::stuck:
      case SurfaceFaultKind::oscillating:
        force_position(*fault, k, params_.dt_ns, actuator);
        break;
      case SurfaceFaultKind::lock_in_place:
        // Not stepped: it keeps its position of t_{k-1} (Rupp Eq. 2.2, u_bar_j = where the
        // surface was when the fault began).
        break;
      case SurfaceFaultKind::floating:
        // Free of its actuator it streamlines (zero deflection); the actuator's own lag and
        // rate limit stand in for the hinge dynamics so that the position stays continuous.
        actuator.step(0.0);
        break;
      case SurfaceFaultKind::hard_over: {
        // Runaway: a full rate-limited step toward the stop per base step; set_position clamps.
        const double max_step_rad = params_.aircraft.surfaces[si].rate_limit_radps * dt_s_;
        actuator.set_position(fault->to == HardOverLimit::max ? actuator.position() + max_step_rad
                                                              : actuator.position() - max_step_rad);
        break;
      }
      case SurfaceFaultKind::none:
        break;
    }
  }
  model::SurfaceVector deflection(n);
  for (int i = 0; i < n; ++i) deflection[i] = actuators_[static_cast<std::size_t>(i)].position();

  double throttle = throttle_prev;
  if (std::isfinite(in.throttle_cmd)) {
    // Same exact ZOH lag as the surfaces, on the command clamped to its range.
    const double cmd = std::clamp(in.throttle_cmd, 0.0, 1.0);
    throttle = std::clamp(throttle_prev + throttle_lag_gain_ * (cmd - throttle_prev), 0.0, 1.0);
  }

  // Wind held over the step, from the state at t_{k-1}.
  if (wind_) {
    out_.wind =
        wind_->step(k, -out_.state.position_N_m.z(), out_.air.airspeed_mps, out_.state.q_NB);
  }
  const Eigen::Vector3d wind_N_mps = out_.wind.wind_N_mps;
  const Eigen::Vector3d omega_g_B_radps = out_.wind.turbulence_rates_B_radps;

  // Rigid body from t_{k-1} to t_k, controls linear in time across the base step.
  const int m = params_.substeps;
  const double h_s = static_cast<double>(params_.dt_ns) * 1e-9 / m;
  model::ControlState u;
  u.deflection_rad.resize(n);
  // Effectiveness of step k over the whole step: a fault governs [t_{k-1}, t_k].
  u.effectiveness.resize(n);
  for (int i = 0; i < n; ++i)
    u.effectiveness[i] = effectiveness_of(active[static_cast<std::size_t>(i)]);
  int j = 0;
  auto f = [&](const model::RigidBodyState& x, double tau) {
    const double t = (j + tau) / m;
    u.deflection_rad = (1.0 - t) * deflection_prev + t * deflection;
    u.throttle = (1.0 - t) * throttle_prev + t * throttle;
    return model_.derivative(x, u, wind_N_mps, omega_g_B_radps);
  };
  model::RigidBodyState x = out_.state;
  for (j = 0; j < m; ++j) x = rk4_step(x, h_s, f);

  out_.step = k;
  out_.state = x;
  out_.deflection_rad = deflection;
  out_.throttle = throttle;
  fill_fault_truth(active, n, out_);
  fill_derived_outputs(model_, out_);
  return out_;
}

}  // namespace fdisim::plant
