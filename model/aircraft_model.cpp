// SPDX-License-Identifier: MIT
#include "model/aircraft_model.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <utility>

#include <Eigen/LU>

namespace fdisim::model {
namespace {

// Below this airspeed the non-dimensional rates and sideslip are taken as zero: their
// contributions vanish with the dynamic pressure anyway (qbar * p~ ~ V p).
constexpr double kMinAirspeed_mps = 1e-6;

struct CoefficientArgs {
  double alpha, alpha2, alpha3, alpha4, beta, abs_beta, p_hat, q_hat, r_hat, p, q, r;
};

// SMAC-FDI Eq. (2) and below (linear terms); Rupp Eq. A.10-A.11 (polynomial in alpha).
inline double evaluate(const CoefficientTerms& c, const CoefficientArgs& a) {
  return c.constant + c.alpha * a.alpha + c.alpha2 * a.alpha2 + c.alpha3 * a.alpha3 +
         c.alpha4 * a.alpha4 + c.beta * a.beta + c.abs_beta * a.abs_beta + c.p_hat * a.p_hat +
         c.q_hat * a.q_hat + c.r_hat * a.r_hat + c.p * a.p + c.q * a.q + c.r * a.r;
}

// Rotation matrix of the unit version of q_NB: intermediate RK4 stages carry a slightly
// non-unit quaternion, and their derivatives should be those of a proper rotation.
Eigen::Matrix3d rotation_NB(const Eigen::Quaterniond& q_NB) {
  const double inv_norm = 1.0 / std::sqrt(q_NB.squaredNorm());
  return Eigen::Quaterniond(q_NB.coeffs() * inv_norm).toRotationMatrix();
}

AirData air_data_from(const Eigen::Vector3d& v_air_B, double rho) {
  AirData air;
  air.airspeed_mps = v_air_B.norm();
  air.alpha_rad = std::atan2(v_air_B.z(), v_air_B.x());
  air.beta_rad = air.airspeed_mps > kMinAirspeed_mps
                     ? std::asin(std::clamp(v_air_B.y() / air.airspeed_mps, -1.0, 1.0))
                     : 0.0;
  air.dynamic_pressure_Pa = 0.5 * rho * air.airspeed_mps * air.airspeed_mps;
  return air;
}

}  // namespace

AircraftModel::AircraftModel(AircraftParams params) : params_(std::move(params)) {
  params_.validate();
  inertia_inv_ = params_.inertia_B_kgm2.inverse();
}

AirData AircraftModel::air_data(const RigidBodyState& x, const Eigen::Vector3d& wind_N_mps) const {
  const Eigen::Matrix3d R_NB = rotation_NB(x.q_NB);
  return air_data_from(x.velocity_B_mps - R_NB.transpose() * wind_N_mps, params_.air_density_kgpm3);
}

ForcesMoments AircraftModel::forces_moments(const RigidBodyState& x, const ControlState& u,
                                            const AirData& air,
                                            const Eigen::Vector3d& turbulence_rates_B_radps) const {
  const AircraftParams& P = params_;
  const int n = static_cast<int>(P.surfaces.size());
  assert(u.deflection_rad.size() == n);
  assert(u.effectiveness.size() == 0 || u.effectiveness.size() == n);

  const double V = air.airspeed_mps;
  // Rates relative to the air mass in the damping terms (omega - omega_g; exact for zero).
  const Eigen::Vector3d w = x.omega_B_radps - turbulence_rates_B_radps;
  const double alpha = air.alpha_rad, beta = air.beta_rad;
  CoefficientArgs args{alpha,
                       alpha * alpha,
                       alpha * alpha * alpha,
                       alpha * alpha * alpha * alpha,
                       beta,
                       std::abs(beta),
                       0.0,
                       0.0,
                       0.0,
                       w.x(),
                       w.y(),
                       w.z()};
  if (V > kMinAirspeed_mps) {
    // Non-dimensional rates, SMAC-FDI below Eq. (2).
    const double inv_2V = 0.5 / V;
    args.p_hat = P.span_m * w.x() * inv_2V;
    args.q_hat = P.chord_m * w.y() * inv_2V;
    args.r_hat = P.span_m * w.z() * inv_2V;
  }

  double CX = evaluate(P.CX, args), CY = evaluate(P.CY, args), CZ = evaluate(P.CZ, args);
  double Cl = evaluate(P.Cl, args), Cm = evaluate(P.Cm, args), Cn = evaluate(P.Cn, args);
  const bool has_effectiveness = u.effectiveness.size() == n;
  for (int i = 0; i < n; ++i) {
    const SurfaceParams& s = P.surfaces[static_cast<std::size_t>(i)];
    const double d =
        has_effectiveness ? u.effectiveness[i] * u.deflection_rad[i] : u.deflection_rad[i];
    CX += s.dCX * d;
    CY += s.dCY * d;
    CZ += s.dCZ * d;
    Cl += s.dCl * d;
    Cm += s.dCm * d;
    Cn += s.dCn * d;
  }

  const double qbar_S = air.dynamic_pressure_Pa * P.wing_area_m2;
  ForcesMoments fm;
  if (P.force_axes == ForceAxes::body) {
    fm.aero_force_B_N = qbar_S * Eigen::Vector3d(CX, CY, CZ);
  } else {
    // Wind axes (Rupp Eq. 5.4, 5.7): x_W along the relative wind, z_W in the body x-z plane.
    // Drag D = qbar S CX opposes the relative wind, side force Y = qbar S CY along y_W, lift
    // L = qbar S CZ along -z_W (perpendicular to the wind, "up" for positive CZ):
    // F_W = [-D, Y, -L], F_B = C_BW(alpha, beta) F_W with the columns of C_BW being
    // x_W, y_W, z_W resolved in B.
    const double ca = std::cos(air.alpha_rad), sa = std::sin(air.alpha_rad);
    const double cb = std::cos(air.beta_rad), sb = std::sin(air.beta_rad);
    Eigen::Matrix3d C_BW;
    // clang-format off
    C_BW << ca * cb, -ca * sb, -sa,
            sb,       cb,      0.0,
            sa * cb, -sa * sb, ca;
    // clang-format on
    fm.aero_force_B_N = C_BW * (qbar_S * Eigen::Vector3d(-CX, CY, -CZ));
  }
  fm.thrust_force_B_N = Eigen::Vector3d(u.throttle * P.thrust.max_thrust_N, 0.0, 0.0);
  // SMAC-FDI Eq. (2): L = qbar S b C_L, M = qbar S c C_M, N = qbar S b C_N.
  fm.moment_B_Nm = qbar_S * Eigen::Vector3d(P.span_m * Cl, P.chord_m * Cm, P.span_m * Cn);
  return fm;
}

RigidBodyDerivative AircraftModel::derivative(
    const RigidBodyState& x, const ControlState& u, const Eigen::Vector3d& wind_N_mps,
    const Eigen::Vector3d& turbulence_rates_B_radps) const {
  const AircraftParams& P = params_;
  const Eigen::Matrix3d R_NB = rotation_NB(x.q_NB);
  const Eigen::Vector3d& v = x.velocity_B_mps;
  const Eigen::Vector3d& w = x.omega_B_radps;
  // v_air = v - wind, both in B.
  const AirData air = air_data_from(v - R_NB.transpose() * wind_N_mps, P.air_density_kgpm3);
  const ForcesMoments fm = forces_moments(x, u, air, turbulence_rates_B_radps);

  // Gravity m g along N-down, in B: the third row of R_NB.
  const Eigen::Vector3d gravity_B = (P.mass_kg * P.gravity_mps2) * R_NB.row(2).transpose();
  const Eigen::Vector3d force_B = fm.aero_force_B_N + fm.thrust_force_B_N + gravity_B;

  RigidBodyDerivative d;
  d.position_N_mps = R_NB * v;
  d.velocity_B_mps2 = force_B / P.mass_kg - w.cross(v);
  // SMAC-FDI Eq. (1).
  d.omega_B_radps2 = inertia_inv_ * (fm.moment_B_Nm - w.cross(P.inertia_B_kgm2 * w));
  // Rupp Eq. 5.12: q_dot = 1/2 q (x) (0, omega), stored (w, x, y, z).
  const double qw = x.q_NB.w();
  const Eigen::Vector3d qv = x.q_NB.vec();
  d.q_NB_dot[0] = -0.5 * qv.dot(w);
  d.q_NB_dot.tail<3>() = 0.5 * (qw * w + qv.cross(w));
  return d;
}

Eigen::Vector3d AircraftModel::specific_force_B(const ForcesMoments& fm) const {
  return (fm.aero_force_B_N + fm.thrust_force_B_N) / params_.mass_kg;
}

}  // namespace fdisim::model
