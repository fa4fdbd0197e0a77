// SPDX-License-Identifier: MIT
#include "diagnosis/smac_fdi/residual_generator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "diagnosis/smac_fdi/process_noise.h"

namespace fdisim::diagnosis::smac_fdi {

using numerics::LowPass;

namespace {

bool finite(const ResidualGenerator::Input& in) {
  return in.gyro_B_radps.allFinite() && std::isfinite(in.air.airspeed_mps) &&
         std::isfinite(in.air.alpha_rad) && std::isfinite(in.air.beta_rad) &&
         in.deflection_cmd_rad.allFinite() && in.accel_B_mps2.allFinite();
}

}  // namespace

ResidualGenerator::ResidualGenerator(Params params)
    : params_(std::move(params)), model_(params_.model) {
  if (!(params_.dt_s > 0.0)) throw std::invalid_argument("ResidualGenerator.dt_s: expected > 0");
  if (!((params_.Rv_diag.array() > 0.0).all())) {
    throw std::invalid_argument("ResidualGenerator.Rv_diag: expected every entry > 0");
  }
  if (!((params_.Rw_diag.array() >= 0.0).all())) {
    throw std::invalid_argument("ResidualGenerator.Rw_diag: expected every entry >= 0");
  }
  if (!params_.x0.allFinite()) throw std::invalid_argument("ResidualGenerator.x0: not finite");
  const Eigen::Matrix3d P0s = 0.5 * (params_.P0 + params_.P0.transpose());
  if (!params_.P0.allFinite() || (params_.P0 - P0s).norm() > 1e-12 ||
      P0s.ldlt().info() != Eigen::Success || !(P0s.ldlt().vectorD().array() >= 0.0).all()) {
    throw std::invalid_argument(
        "ResidualGenerator.P0: expected a symmetric positive semi-definite matrix");
  }
  if (!(params_.air_filter_hz >= 0.0)) {
    throw std::invalid_argument("ResidualGenerator.air_filter_hz: expected >= 0 (0: no filter)");
  }
  if (params_.beta_from_accel && params_.model.aircraft.CY.beta == 0.0) {
    throw std::invalid_argument(
        "ResidualGenerator.beta_from_accel: the aircraft's C_Ybeta is 0, sideslip is not "
        "observable");
  }
  if (params_.air_filter_hz > 0.0) {
    for (LowPass& lp : air_lp_) {
      lp = LowPass(params_.air_filter_hz, params_.dt_s, "ResidualGenerator.air_filter_hz");
    }
  }
  state_.x_pred = params_.x0;
  state_.P_pred = params_.P0;
}

double ResidualGenerator::beta_from_accel(double airspeed_mps, const Input& in) const {
  const model::AircraftParams& P = params_.model.aircraft;
  const double V = std::max(airspeed_mps, params_.model.min_airspeed_mps);
  const double qbar_S = 0.5 * P.air_density_kgpm3 * V * V * P.wing_area_m2;
  // Side force C_Y = C_Y,rest + C_Ybeta beta = m a_y / (qbar S), solved for beta.
  double cy_rest = P.CY.constant;
  for (int i = 0; i < model_.surface_count(); ++i) {
    cy_rest += P.surfaces[static_cast<std::size_t>(i)].dCY * in.deflection_cmd_rad[i];
  }
  return (P.mass_kg * in.accel_B_mps2.y() / qbar_S - cy_rest) / P.CY.beta;
}

ResidualGenerator::Output ResidualGenerator::step(const Input& in) {
  Output out;
  if (in.deflection_cmd_rad.size() != model_.surface_count() || !finite(in)) {
    // Step contract: bad data is reported, not thrown; the filter holds.
    out.valid = false;
    out.estimate_radps = state_.x_pred;
    ++state_.rejected_steps;
    return out;
  }
  const double Ts = params_.dt_s;
  AirInput air = in.air;
  if (params_.air_filter_hz > 0.0) {
    if (!air_seeded_) {
      air_lp_[0].reset(air.airspeed_mps);
      air_lp_[1].reset(air.alpha_rad);
    }
    air.airspeed_mps = air_lp_[0].step(air.airspeed_mps);
    air.alpha_rad = air_lp_[1].step(air.alpha_rad);
  }
  if (params_.beta_from_accel) air.beta_rad = beta_from_accel(air.airspeed_mps, in);
  if (params_.air_filter_hz > 0.0) {
    if (!air_seeded_) air_lp_[2].reset(air.beta_rad);
    air.beta_rad = air_lp_[2].step(air.beta_rad);
    air_seeded_ = true;
  }
  state_.air_filtered = air;
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  // Sec. 3.1: residual = innovation.
  out.residual_radps = in.gyro_B_radps - state_.x_pred;
  // Sec. 3.1.1 (1)-(3), H = I3.
  const Eigen::Matrix3d S = state_.P_pred + Eigen::Matrix3d(params_.Rv_diag.asDiagonal());
  state_.gain = state_.P_pred * S.inverse();
  const Eigen::Vector3d x_upd = state_.x_pred + state_.gain * out.residual_radps;
  const Eigen::Matrix3d P_upd = (I - state_.gain) * state_.P_pred;
  // Sec. 3.1.2: phi = I + F Ts at the updated estimate; Eq. (4): R_w,k.
  state_.F = model_.jacobian(x_upd, air);
  const Eigen::Matrix3d phi = I + state_.F * Ts;
  state_.Rwk = discrete_process_noise(state_.F, params_.Rw_diag, Ts);
  // Sec. 3.1.1 (4), kept exactly symmetric.
  const Eigen::Matrix3d P_next = phi * P_upd * phi.transpose() + state_.Rwk;
  state_.P_pred = 0.5 * (P_next + P_next.transpose());
  // Sec. 3.1.1 (5): Euler step of Eq. (1).
  state_.x_pred = x_upd + model_.omega_dot(x_upd, air, in.deflection_cmd_rad) * Ts;
  out.estimate_radps = x_upd;
  return out;
}

}  // namespace fdisim::diagnosis::smac_fdi
