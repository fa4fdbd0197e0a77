// SPDX-License-Identifier: MIT
#include "control/autopilot.h"
#include "numerics/units.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace fdisim::control {
namespace {

using fdisim::numerics::kPi;

[[noreturn]] void fail(const std::string& field, const std::string& expected, double found) {
  std::ostringstream msg;
  msg << "Autopilot::Params." << field << " must be " << expected << ", found " << found;
  throw std::invalid_argument(msg.str());
}

void require_finite(const std::string& field, double value) {
  if (!std::isfinite(value)) fail(field, "finite", value);
}

void require_positive(const std::string& field, double value) {
  // !(value > 0) rejects NaN too.
  if (!(value > 0.0) || !std::isfinite(value)) fail(field, "> 0 and finite", value);
}

void require_non_negative(const std::string& field, double value) {
  if (!(value >= 0.0) || !std::isfinite(value)) fail(field, ">= 0 and finite", value);
}

// Every gain within its table's range, finite.
struct GainCheck {
  void field(const fields::Field& f, double value) const {
    const std::string name = std::string("gains.") + f.name;
    if (f.range.min_open) {
      require_positive(name, value);
    } else {
      require_non_negative(name, value);
    }
  }
};

void validate_gains(AutopilotGains g) {
  GainCheck check;
  visit_fields(check, g);
}

// Discrete first-order low-pass y += a (x - y): exact for a piecewise-constant input.
double lowpass_gain(double dt_s, double tau_s) {
  return tau_s > 0.0 ? 1.0 - std::exp(-dt_s / tau_s) : 1.0;
}

double wrap_pi(double angle_rad) {
  if (angle_rad > -kPi && angle_rad <= kPi) return angle_rad;
  // remainder gives [-pi, pi]; no loop, so a huge or infinite sample cannot stall a step.
  const double wrapped = std::remainder(angle_rad, 2.0 * kPi);
  return wrapped <= -kPi ? wrapped + 2.0 * kPi : wrapped;
}

// One low-pass step; a non-finite sample is not taken (the filter holds) and is counted.
void lowpass(double& state, double sample, double gain, std::int64_t& rejected) {
  if (!std::isfinite(sample)) {
    ++rejected;
    return;
  }
  state += gain * (sample - state);
}

// Integrator with authority clamp and conditional integration: it does not move further in
// the direction the saturated output already is.
void integrate(double& state, double increment, double limit, bool saturated_high,
               bool saturated_low) {
  if ((increment > 0.0 && saturated_high) || (increment < 0.0 && saturated_low)) return;
  state = std::clamp(state + increment, -limit, limit);
}

}  // namespace

Autopilot::Autopilot(Params params) : params_(std::move(params)) {
  const Params& p = params_;
  require_positive("dt_s", p.dt_s);
  require_finite("reference.airspeed_mps", p.reference.airspeed_mps);
  require_finite("reference.altitude_m", p.reference.altitude_m);
  require_finite("reference.heading_rad", p.reference.heading_rad);
  if (!(p.reference.airspeed_mps > 0.0)) {
    fail("reference.airspeed_mps", "> 0", p.reference.airspeed_mps);
  }
  validate_gains(p.gains);
  if (!(p.trim_throttle >= 0.0 && p.trim_throttle <= 1.0)) {
    fail("trim_throttle", "in [0, 1]", p.trim_throttle);
  }
  require_finite("trim_pitch_rad", p.trim_pitch_rad);

  const auto n = p.surfaces.size();
  if (n == 0 || n > static_cast<std::size_t>(model::kMaxSurfaces)) {
    fail("surfaces.size()", "in [1, " + std::to_string(model::kMaxSurfaces) + "]",
         static_cast<double>(n));
  }
  if (p.trim_deflection_rad.size() != static_cast<Eigen::Index>(n)) {
    fail("trim_deflection_rad.size()", "equal to surfaces.size() = " + std::to_string(n),
         static_cast<double>(p.trim_deflection_rad.size()));
  }
  n_surfaces_ = static_cast<int>(n);

  std::array<double, 3> sum_squares{0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < n; ++i) {
    const AllocatedSurface& s = p.surfaces[i];
    const std::string field = "surfaces[" + std::to_string(i) + "] (" + s.name + ")";
    double effectiveness = 0.0;
    if (s.group == "aileron") {
      axis_[i] = kRoll;
      effectiveness = s.dCl;
    } else if (s.group == "elevator") {
      axis_[i] = kPitch;
      effectiveness = s.dCm;
    } else if (s.group == "rudder") {
      axis_[i] = kYaw;
      effectiveness = s.dCn;
    } else {
      throw std::invalid_argument("Autopilot::Params." + field +
                                  ".group must be aileron, elevator or rudder, found \"" + s.group +
                                  "\"");
    }
    require_finite(field + ".dCl", s.dCl);
    require_finite(field + ".dCm", s.dCm);
    require_finite(field + ".dCn", s.dCn);
    require_finite(field + ".min_rad", s.min_rad);
    require_finite(field + ".max_rad", s.max_rad);
    if (!(s.min_rad < s.max_rad)) {
      fail(field + ".max_rad", "> min_rad = " + std::to_string(s.min_rad), s.max_rad);
    }
    const double trim = p.trim_deflection_rad[static_cast<Eigen::Index>(i)];
    if (!(trim >= s.min_rad && trim <= s.max_rad)) {
      fail("trim_deflection_rad[" + std::to_string(i) + "] (" + s.name + ")",
           "within [" + std::to_string(s.min_rad) + ", " + std::to_string(s.max_rad) + "]", trim);
    }
    sum_squares[static_cast<std::size_t>(axis_[i])] += effectiveness * effectiveness;
    alloc_gain_[i] = effectiveness;
    effectiveness_[i] = effectiveness;
  }
  const char* group_names[3] = {"aileron", "elevator", "rudder"};
  const char* coefficient_names[3] = {"dCl", "dCm", "dCn"};
  for (int a = 0; a < 3; ++a) {
    if (!(sum_squares[static_cast<std::size_t>(a)] > 0.0)) {
      throw std::invalid_argument(
          std::string("Autopilot::Params.surfaces must contain at least one surface of group \"") +
          group_names[a] + "\" with a non-zero " + coefficient_names[a] + ", found none");
    }
  }
  for (int i = 0; i < n_surfaces_; ++i) {
    alloc_gain_[static_cast<std::size_t>(i)] /=
        sum_squares[static_cast<std::size_t>(axis_[static_cast<std::size_t>(i)])];
  }

  const AutopilotGains& g = p.gains;
  a_gyro_ = lowpass_gain(p.dt_s, g.tau_gyro_s);
  a_attitude_ = lowpass_gain(p.dt_s, g.tau_attitude_s);
  a_heading_ = lowpass_gain(p.dt_s, g.tau_heading_s);
  a_altitude_ = lowpass_gain(p.dt_s, g.tau_altitude_s);
  a_airspeed_ = lowpass_gain(p.dt_s, g.tau_airspeed_s);
  a_washout_ = lowpass_gain(p.dt_s, g.tau_yaw_washout_s);
  a_lateral_accel_ = lowpass_gain(p.dt_s, g.tau_lateral_accel_s);
}

void Autopilot::allocate(const Eigen::Vector3d& moment_demand, model::SurfaceVector& command_rad,
                         SurfaceMask available) const {
  allocate(moment_demand, command_rad, available, nullptr);
}

void Autopilot::allocate(const Eigen::Vector3d& moment_demand, model::SurfaceVector& command_rad,
                         SurfaceMask available, Saturation* saturation) const {
  command_rad.resize(n_surfaces_);
  if (saturation != nullptr) *saturation = Saturation{};
  // Per axis: the sum of dc_j^2 over its available surfaces, only where one is missing (the
  // full-group gains are kept otherwise, so an all-available mask changes no bit).
  std::array<bool, 3> reduced{};
  std::array<double, 3> sum_available{};
  for (int i = 0; i < n_surfaces_; ++i) {
    const auto si = static_cast<std::size_t>(i);
    const auto axis = static_cast<std::size_t>(axis_[si]);
    if ((available >> i) & 1u) {
      sum_available[axis] += effectiveness_[si] * effectiveness_[si];
    } else {
      reduced[axis] = true;
    }
  }
  for (std::size_t a = 0; a < 3; ++a) {
    if (!(sum_available[a] > 0.0)) reduced[a] = false;  // nothing left: keep the whole group
  }
  for (int i = 0; i < n_surfaces_; ++i) {
    const auto si = static_cast<std::size_t>(i);
    const AllocatedSurface& s = params_.surfaces[si];
    const auto sa = static_cast<std::size_t>(axis_[si]);
    double gain = alloc_gain_[si];
    if (reduced[sa]) {
      // delta_i = trim_i + u dc_i / sum_{j available} dc_j^2; an unavailable one holds trim.
      gain = ((available >> i) & 1u) ? effectiveness_[si] / sum_available[sa] : 0.0;
    }
    // delta_i = trim_i + u dc_i / sum dc_j^2 (minimum-norm within the group)
    const double unclamped = params_.trim_deflection_rad[i] + gain * moment_demand[axis_[si]];
    command_rad[i] = std::clamp(unclamped, s.min_rad, s.max_rad);
    if (saturation == nullptr || gain == 0.0) continue;
    // Which way would a larger demand push this clamped surface?
    if (unclamped >= s.max_rad) {
      (gain > 0.0 ? saturation->high : saturation->low)[sa] = true;
    } else if (unclamped <= s.min_rad) {
      (gain > 0.0 ? saturation->low : saturation->high)[sa] = true;
    }
  }
}

Autopilot::Output Autopilot::step(const AutopilotMeasurement& y, SurfaceMask available) {
  const AutopilotGains& g = params_.gains;
  const AutopilotReference& ref = params_.reference;
  const double dt = params_.dt_s;
  State& x = state_;

  // Measurement filters, seeded on the first step so that engaging causes no transient. A
  // single pitot sample (5 m/s noise) is a poor seed: the airspeed filter starts at the
  // reference, the autopilot being engaged at trim.
  if (x.steps == 0) {
    x.omega_f_radps = y.omega_B_radps;
    x.euler_f_rad = y.euler_rad;
    x.altitude_f_m = y.altitude_m;
    x.airspeed_f_mps = ref.airspeed_mps;
    x.r_lowpass_radps = y.omega_B_radps.z();
    // A non-finite first sample seeds at the engagement (trim) values instead.
    for (int i = 0; i < 3; ++i) {
      if (!std::isfinite(x.omega_f_radps[i])) x.omega_f_radps[i] = 0.0;
    }
    if (!std::isfinite(x.r_lowpass_radps)) x.r_lowpass_radps = 0.0;
    // Engaged at trim: no sideslip, a_y = 0 (so that a first noisy sample is no kick).
    x.lateral_accel_f_mps2 = 0.0;
    const double engaged_euler[3] = {0.0, params_.trim_pitch_rad, ref.heading_rad};
    for (int i = 0; i < 3; ++i) {
      if (!std::isfinite(x.euler_f_rad[i])) x.euler_f_rad[i] = engaged_euler[i];
    }
    if (!std::isfinite(x.altitude_f_m)) x.altitude_f_m = ref.altitude_m;
  } else {
    std::int64_t& rejected = x.rejected_samples;
    for (int i = 0; i < 3; ++i) lowpass(x.omega_f_radps[i], y.omega_B_radps[i], a_gyro_, rejected);
    lowpass(x.euler_f_rad.x(), y.euler_rad.x(), a_attitude_, rejected);
    lowpass(x.euler_f_rad.y(), y.euler_rad.y(), a_attitude_, rejected);
    // Yaw wraps at +-pi: filter the wrapped difference.
    if (std::isfinite(y.euler_rad.z())) {
      x.euler_f_rad.z() =
          wrap_pi(x.euler_f_rad.z() + a_heading_ * wrap_pi(y.euler_rad.z() - x.euler_f_rad.z()));
    } else {
      ++rejected;
    }
    lowpass(x.altitude_f_m, y.altitude_m, a_altitude_, rejected);
    lowpass(x.airspeed_f_mps, y.airspeed_mps, a_airspeed_, rejected);
    x.r_lowpass_radps += a_washout_ * (x.omega_f_radps.z() - x.r_lowpass_radps);
    // Only when used, so that the default loop counts and computes exactly what it did.
    if (g.k_lateral_accel > 0.0 || g.ki_lateral_accel > 0.0) {
      lowpass(x.lateral_accel_f_mps2, y.accel_B_mps2.y(), a_lateral_accel_, rejected);
    }
  }
  ++x.steps;
  const double p = x.omega_f_radps.x();
  const double q = x.omega_f_radps.y();
  const double r_washed = x.omega_f_radps.z() - x.r_lowpass_radps;
  const double phi = x.euler_f_rad.x();
  const double theta = x.euler_f_rad.y();
  const double psi = x.euler_f_rad.z();

  Output out;

  // Airspeed -> throttle: delta_T = delta_T,trim + k e_V + I_V
  const double e_airspeed = ref.airspeed_mps - x.airspeed_f_mps;
  const double throttle_unclamped =
      params_.trim_throttle + g.k_airspeed * e_airspeed + x.i_airspeed;
  out.throttle_cmd = std::clamp(throttle_unclamped, 0.0, 1.0);

  // Altitude -> pitch command: theta_cmd = theta_trim + k e_h + I_h, limited
  const double e_altitude = ref.altitude_m - x.altitude_f_m;
  const double theta_offset_unclamped = g.k_altitude * e_altitude + x.i_altitude_rad;
  const double theta_offset =
      std::clamp(theta_offset_unclamped, -g.pitch_cmd_limit_rad, g.pitch_cmd_limit_rad);
  const double e_pitch = params_.trim_pitch_rad + theta_offset - theta;

  // Heading -> bank command: phi_cmd = k e_psi + I_psi, limited
  const double e_heading = wrap_pi(ref.heading_rad - psi);
  const double phi_cmd_unclamped = g.k_heading * e_heading + x.i_heading_rad;
  const double phi_cmd = std::clamp(phi_cmd_unclamped, -g.bank_cmd_limit_rad, g.bank_cmd_limit_rad);
  const double e_roll = phi_cmd - phi;

  // Moment demands (non-dimensional coefficients)
  Eigen::Vector3d demand;
  demand[kRoll] = g.k_roll * e_roll - g.k_roll_rate * p + x.i_roll;
  demand[kPitch] = g.k_pitch * e_pitch - g.k_pitch_rate * q + x.i_pitch;
  demand[kYaw] = -g.k_yaw_rate * r_washed + x.i_sideslip;
  // beta > 0 gives a_y < 0 (C_Ybeta < 0): -a_y pushes the nose into the wind as +beta does.
  if (g.k_lateral_accel > 0.0) demand[kYaw] -= g.k_lateral_accel * x.lateral_accel_f_mps2;
  x.moment_demand = demand;

  Saturation sat;
  allocate(demand, out.command_rad, available, &sat);

  // Integrators advance after the output is formed (I_{k+1} = I_k + Ki e_k dt), frozen in the
  // direction of a saturated output.
  integrate(x.i_airspeed, g.ki_airspeed * e_airspeed * dt, g.i_airspeed_limit,
            throttle_unclamped >= 1.0, throttle_unclamped <= 0.0);
  // A saturated pitch axis cannot follow a larger pitch command either.
  integrate(x.i_altitude_rad, g.ki_altitude * e_altitude * dt, g.i_altitude_limit,
            theta_offset_unclamped >= g.pitch_cmd_limit_rad || sat.high[kPitch],
            theta_offset_unclamped <= -g.pitch_cmd_limit_rad || sat.low[kPitch]);
  integrate(x.i_pitch, g.ki_pitch * e_pitch * dt, g.i_pitch_limit, sat.high[kPitch],
            sat.low[kPitch]);
  integrate(x.i_heading_rad, g.ki_heading * e_heading * dt, g.i_heading_limit,
            phi_cmd_unclamped >= g.bank_cmd_limit_rad || sat.high[kRoll],
            phi_cmd_unclamped <= -g.bank_cmd_limit_rad || sat.low[kRoll]);
  integrate(x.i_roll, g.ki_roll * e_roll * dt, g.i_roll_limit, sat.high[kRoll], sat.low[kRoll]);
  // Positive Cn yaws the nose right, which reduces a positive beta (beta_dot ~ -r, SMAC-FDI
  // Eq. 3): integrate +beta. The integrator is the beta filter (0.049 rad vane noise).
  if (std::isfinite(y.beta_rad)) {
    double increment = g.ki_sideslip * y.beta_rad * dt;
    // The same integrator on the accelerometer's sideslip (-a_y, sign as above).
    if (g.ki_lateral_accel > 0.0) increment -= g.ki_lateral_accel * x.lateral_accel_f_mps2 * dt;
    integrate(x.i_sideslip, increment, g.i_sideslip_limit, sat.high[kYaw], sat.low[kYaw]);
  } else {
    ++x.rejected_samples;
  }
  return out;
}

}  // namespace fdisim::control
