// SPDX-License-Identifier: MIT
#include "diagnosis/smac_fdi/smac_fdi.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace fdisim::diagnosis::smac_fdi {

SmacFdi::Params SmacFdi::with_dt(Params p) {
  if (!(p.dt_s > 0.0)) throw std::invalid_argument("SmacFdi.dt_s: expected > 0");
  p.residual.dt_s = p.detector.dt_s = p.excitation.dt_s = p.health.dt_s = p.isolator.dt_s =
      p.lock_in.dt_s = p.response.dt_s = p.dt_s;
  p.lock_in.omega_radps = p.excitation.omega_radps;
  if (p.use_lock_in) {
    for (double w : p.excitation.surface_omega_radps) {
      if (w != 0.0 && w != p.excitation.omega_radps) {
        throw std::invalid_argument(
            "SmacFdi.excitation.surface_omega_radps: the lock-in evaluator takes one omega "
            "(expected none or 0 with use_lock_in)");
      }
    }
  }
  if (p.use_lock_in && p.use_response) {
    throw std::invalid_argument("SmacFdi: use_lock_in and use_response exclude each other");
  }
  p.isolator.use_verdict = p.use_lock_in;
  p.isolator.use_response = p.use_response;
  return p;
}

SmacFdi::SmacFdi(Params params)
    : params_(with_dt(std::move(params))),
      n_(static_cast<int>(params_.residual.model.aircraft.surfaces.size())),
      residual_(params_.residual),
      detector_(params_.detector),
      excitation_(params_.excitation),
      health_(params_.health),
      isolator_(params_.isolator),
      lock_in_(params_.lock_in),
      response_(params_.response) {
  if (health_.surface_count() != n_) {
    throw std::invalid_argument("SmacFdi.health.channels: expected one per aircraft surface (" +
                                std::to_string(n_) + ")");
  }
  if (static_cast<int>(params_.isolator.surfaces.size()) != n_) {
    throw std::invalid_argument("SmacFdi.isolator.surfaces: expected one per aircraft surface (" +
                                std::to_string(n_) + ")");
  }
  last_.lambda_rad = model::SurfaceVector::Zero(n_);
  last_.excitation_rad = model::SurfaceVector::Zero(n_);
  previous_u_ = model::SurfaceVector::Zero(n_);
  partners_.resize(static_cast<std::size_t>(n_));
  for (int i = 0; i < n_; ++i) {
    for (int j = 0; j < n_; ++j) {
      if (j != i && params_.isolator.surfaces[static_cast<std::size_t>(j)].axis ==
                        params_.isolator.surfaces[static_cast<std::size_t>(i)].axis) {
        partners_[static_cast<std::size_t>(i)].push_back(j);
      }
    }
  }
}

SmacFdi::Output SmacFdi::step(const Input& in) {
  Output out;
  out.valid = in.command_rad.size() == n_ && in.command_rad.allFinite() &&
              in.euler_rad.allFinite() && in.gyro_B_radps.allFinite() &&
              in.accel_B_mps2.allFinite() && std::isfinite(in.air.airspeed_mps) &&
              std::isfinite(in.air.alpha_rad) && std::isfinite(in.air.beta_rad);
  if (!out.valid) {
    // Step contract: report and hold; the excitation in progress goes on (a jump to zero
    // would itself disturb the aircraft), the filters do not move.
    out = last_;
    out.valid = false;
    return out;
  }

  // Isolator on the evidence of step k-1 (Sec. 3.5).
  FaultIsolator::Input iso_in;
  iso_in.fault_detected = last_.fault_detected;
  iso_in.lp1_residual_radps = last_.lp1_residual_radps;
  iso_in.lambda_rad = last_.lambda_rad;
  iso_in.verdict = last_.lock_in.verdict;
  iso_in.response = last_.response;
  const FaultIsolator::Output iso = isolator_.step(iso_in);

  // ESG (Sec. 3.3), Eq. (14).
  const ExcitationGenerator::Output esg =
      excitation_.step({iso.surface_under_test, residual_.state().air_filtered.airspeed_mps});
  out.excitation_rad = model::SurfaceVector::Zero(n_);
  if (esg.surface >= 0) out.excitation_rad[esg.surface] = esg.excitation_rad;

  // AHE (Sec. 3.4), Eq. (17); the references for its coherent option.
  ActuatorHealthEvaluator::Input ahe_in{in.command_rad, out.excitation_rad,
                                        model::SurfaceVector::Zero(n_),
                                        model::SurfaceVector::Zero(n_)};
  if (esg.surface >= 0 && health_.any_coherent()) {
    ahe_in.reference_sin[esg.surface] = std::sin(esg.phase_rad);
    ahe_in.reference_cos[esg.surface] = std::cos(esg.phase_rad);
  }
  const ActuatorHealthEvaluator::Output ahe = health_.step(ahe_in);

  // Residual generator (Sec. 3.1) with what the actuators are sent: delta_c + delta_s.
  ResidualGenerator::Input rg_in;
  rg_in.gyro_B_radps = in.gyro_B_radps;
  rg_in.air = in.air;
  rg_in.deflection_cmd_rad = in.command_rad + out.excitation_rad;
  rg_in.accel_B_mps2 = in.accel_B_mps2;
  const ResidualGenerator::Output rg = residual_.step(rg_in);

  if (params_.use_lock_in) out.lock_in = step_lock_in(in.gyro_B_radps, iso.surface_under_test);
  if (params_.use_response) {
    // A new surface under test starts the windows anew.
    if (esg.surface != response_surface_) response_.restart();
    response_surface_ = esg.surface;
    ResponseTest::Input ri;
    ri.active = esg.surface >= 0;
    if (params_.response_attitude) {
      // The yaw angle unwrapped, so that the test's mean tracker sees no jump at +-pi.
      if (!has_euler_) attitude_ = in.euler_rad;
      const Eigen::Vector3d d = in.euler_rad - (has_euler_ ? previous_euler_ : in.euler_rad);
      for (int a = 0; a < 3; ++a)
        attitude_[a] += std::remainder(d[a], 2.0 * 3.14159265358979323846);
      previous_euler_ = in.euler_rad;
      has_euler_ = true;
    }
    ri.rates_radps = params_.response_attitude ? attitude_ : in.gyro_B_radps;
    if (ri.active) {
      const double omega = excitation_.omega_of(esg.surface);
      ri.axis = params_.isolator.surfaces[static_cast<std::size_t>(esg.surface)].axis;
      ri.phase_rad = esg.phase_rad;
      ri.omega_radps = omega;
      ri.expected_radps = expected_response_radps(esg.surface, esg.amplitude_rad, omega,
                                                  in.gyro_B_radps, residual_.state().air_filtered);
      // An angle's amplitude is the rate's over omega (small angles, level flight).
      if (params_.response_attitude) ri.expected_radps /= omega;
    }
    out.response = response_.step(ri);
  }
  previous_gyro_ = in.gyro_B_radps;
  previous_air_ = residual_.state().air_filtered;
  previous_u_ = rg_in.deflection_cmd_rad;
  has_previous_ = true;

  // Fault detector (Sec. 3.2).
  const FaultDetector::Output det = detector_.step({rg.residual_radps});

  out.fault_detected = det.fault_detected;
  out.isolated_surface = iso.isolated_surface;
  out.surface_under_test = iso.surface_under_test;
  out.mode = iso.mode;
  out.gamma1_radps = det.gamma1_radps;
  out.gamma2_radps = det.gamma2_radps;
  out.residual_radps = rg.residual_radps;
  out.lp1_residual_radps = det.lp1_residual_radps;
  out.lambda_rad = ahe.lambda_rad;
  out.excitation_value_rad = esg.excitation_rad;
  last_ = out;
  return out;
}

double SmacFdi::expected_response_radps(int surface, double amplitude_rad, double omega_radps,
                                        const Eigen::Vector3d& gyro_B_radps,
                                        const AirInput& air) const {
  // Derived (response_test.h): the axis's one-state response to B_i delta_s at omega,
  // |B_i| A / |j omega - F_aa|, with B_i = df_a/ddelta_i from Eq. (1) (f is affine in each
  // deflection) and F_aa the Jacobian's diagonal entry (Sec. 3.1.2).
  const TurnRateModel& m = residual_.model();
  const int axis = params_.isolator.surfaces[static_cast<std::size_t>(surface)].axis;
  model::SurfaceVector u = model::SurfaceVector::Zero(n_);
  const double f0 = m.omega_dot(gyro_B_radps, air, u)[axis];
  u[surface] = 1.0;
  const double b = m.omega_dot(gyro_B_radps, air, u)[axis] - f0;
  const double faa = m.jacobian(gyro_B_radps, air)(axis, axis);
  return std::abs(b) * amplitude_rad / std::hypot(omega_radps, faa);
}

LockInHealthEvaluator::Output SmacFdi::step_lock_in(const Eigen::Vector3d& gyro_B_radps,
                                                    int surface) {
  LockInHealthEvaluator::Input li;
  li.surface = surface;
  if (surface >= 0 && has_previous_) {
    const int axis = params_.isolator.surfaces[static_cast<std::size_t>(surface)].axis;
    li = lock_in_sample(residual_.model(), params_.dt_s, surface, axis,
                        partners_[static_cast<std::size_t>(surface)], previous_gyro_, previous_air_,
                        previous_u_, gyro_B_radps);
  }
  return lock_in_.step(li);
}

std::vector<std::string> SmacFdi::signal_names() const {
  std::vector<std::string> names = {
      "fault_detected",   "isolated_surface",     "surface_under_test",   "isolator_mode",
      "gamma1_radps",     "gamma2_radps",         "residual_p_radps",     "residual_q_radps",
      "residual_r_radps", "lp1_residual_p_radps", "lp1_residual_q_radps", "lp1_residual_r_radps",
      "excitation_rad"};
  for (const model::SurfaceParams& s : params_.residual.model.aircraft.surfaces) {
    names.push_back("lambda_" + s.name + "_rad");
  }
  if (params_.use_lock_in) {
    for (const char* n :
         {"lockin_missing_fraction", "lockin_sigma", "lockin_blocks", "lockin_verdict"}) {
      names.emplace_back(n);
    }
  }
  if (params_.use_response) {
    for (const char* n : {"response_rho", "response_se", "response_recovery_rho"}) {
      names.emplace_back(n);
    }
  }
  names.push_back("valid");
  return names;
}

std::vector<double> SmacFdi::signal_values(const Output& o) const {
  std::vector<double> v = {o.fault_detected ? 1.0 : 0.0,
                           static_cast<double>(o.isolated_surface),
                           static_cast<double>(o.surface_under_test),
                           static_cast<double>(static_cast<int>(o.mode)),
                           o.gamma1_radps,
                           o.gamma2_radps,
                           o.residual_radps.x(),
                           o.residual_radps.y(),
                           o.residual_radps.z(),
                           o.lp1_residual_radps.x(),
                           o.lp1_residual_radps.y(),
                           o.lp1_residual_radps.z(),
                           o.excitation_value_rad};
  for (int i = 0; i < n_; ++i) v.push_back(i < o.lambda_rad.size() ? o.lambda_rad[i] : 0.0);
  if (params_.use_lock_in) {
    v.push_back(o.lock_in.missing_fraction);
    v.push_back(o.lock_in.sigma);
    v.push_back(static_cast<double>(o.lock_in.blocks));
    v.push_back(static_cast<double>(static_cast<int>(o.lock_in.verdict)));
  }
  if (params_.use_response) {
    v.push_back(o.response.test.rho);
    v.push_back(o.response.test.se);
    v.push_back(o.response.recovery.rho);
  }
  v.push_back(o.valid ? 1.0 : 0.0);
  return v;
}

}  // namespace fdisim::diagnosis::smac_fdi
