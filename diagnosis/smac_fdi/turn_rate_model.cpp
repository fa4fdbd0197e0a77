// SPDX-License-Identifier: MIT
#include "diagnosis/smac_fdi/turn_rate_model.h"

#include <cassert>
#include <cmath>
#include <stdexcept>
#include <utility>

#include <Eigen/Geometry>
#include <Eigen/LU>

namespace fdisim::diagnosis::smac_fdi {
namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  // clang-format off
  m <<  0.0,   -v.z(),  v.y(),
        v.z(),  0.0,   -v.x(),
       -v.y(),  v.x(),  0.0;
  // clang-format on
  return m;
}

// The coefficient as in model/aircraft_model.cpp (SMAC-FDI Eq. 2 and below), with the
// non-dimensional rates p~ = b p / 2V, q~ = c q / 2V, r~ = b r / 2V.
double coefficient(const model::CoefficientTerms& c, double alpha, double beta,
                   const Eigen::Vector3d& rate_hat, const Eigen::Vector3d& w) {
  const double a2 = alpha * alpha;
  return c.constant + c.alpha * alpha + c.alpha2 * a2 + c.alpha3 * a2 * alpha + c.alpha4 * a2 * a2 +
         c.beta * beta + c.abs_beta * std::abs(beta) + c.p_hat * rate_hat.x() +
         c.q_hat * rate_hat.y() + c.r_hat * rate_hat.z() + c.p * w.x() + c.q * w.y() + c.r * w.z();
}

// d C / d omega [s/rad]: the coefficient is linear in the rates.
Eigen::RowVector3d coefficient_rate_gradient(const model::CoefficientTerms& c, double b_over_2V,
                                             double c_over_2V) {
  return Eigen::RowVector3d(c.p_hat * b_over_2V + c.p, c.q_hat * c_over_2V + c.q,
                            c.r_hat * b_over_2V + c.r);
}

}  // namespace

TurnRateModel::TurnRateModel(Params params) : params_(std::move(params)) {
  params_.aircraft.validate();
  if (!(params_.torque_factor > 0.0) || !std::isfinite(params_.torque_factor)) {
    throw std::invalid_argument("TurnRateModel.torque_factor: expected a finite value > 0");
  }
  if (!(params_.min_airspeed_mps > 0.0)) {
    throw std::invalid_argument("TurnRateModel.min_airspeed_mps: expected a value > 0");
  }
  inertia_ = params_.aircraft.inertia_B_kgm2;
  inertia_inv_ = inertia_.inverse();
}

Eigen::Vector3d TurnRateModel::moment_B_Nm(const Eigen::Vector3d& w, const AirInput& air,
                                           const model::SurfaceVector& deflection_rad) const {
  const model::AircraftParams& P = params_.aircraft;
  assert(deflection_rad.size() == surface_count());
  const double V = std::max(air.airspeed_mps, params_.min_airspeed_mps);
  const double inv_2V = 0.5 / V;
  const Eigen::Vector3d rate_hat(P.span_m * w.x() * inv_2V, P.chord_m * w.y() * inv_2V,
                                 P.span_m * w.z() * inv_2V);
  double Cl = coefficient(P.Cl, air.alpha_rad, air.beta_rad, rate_hat, w);
  double Cm = coefficient(P.Cm, air.alpha_rad, air.beta_rad, rate_hat, w);
  double Cn = coefficient(P.Cn, air.alpha_rad, air.beta_rad, rate_hat, w);
  for (int i = 0; i < surface_count(); ++i) {
    const model::SurfaceParams& s = P.surfaces[static_cast<std::size_t>(i)];
    Cl += s.dCl * deflection_rad[i];
    Cm += s.dCm * deflection_rad[i];
    Cn += s.dCn * deflection_rad[i];
  }
  // SMAC-FDI Eq. (2), scaled by the model-uncertainty factor of Sec. 4.
  const double qbar_S = 0.5 * P.air_density_kgpm3 * air.airspeed_mps * air.airspeed_mps *
                        P.wing_area_m2 * params_.torque_factor;
  return qbar_S * Eigen::Vector3d(P.span_m * Cl, P.chord_m * Cm, P.span_m * Cn);
}

Eigen::Vector3d TurnRateModel::omega_dot(const Eigen::Vector3d& w, const AirInput& air,
                                         const model::SurfaceVector& deflection_rad) const {
  // SMAC-FDI Eq. (1).
  return inertia_inv_ * (moment_B_Nm(w, air, deflection_rad) - w.cross(inertia_ * w));
}

// SMAC-FDI Sec. 3.1.2. The extraction garbled the layout of F(k) (and its list of A terms has
// gaps), so F is derived here from Eq. (1):
//   F = d/domega [I^-1 (k Gamma - omega x I omega)]
//     = I^-1 (k dGamma/domega - [omega]x I + [I omega]x),
// using d(omega x I omega)/domega = [omega]x I - [I omega]x. With Gamma = qbar S (b Cl, c Cm,
// b Cn) and each coefficient linear in the rates, dGamma/domega = qbar S diag(b, c, b) dC/domega
// with dC/dp = C_p~ b/2V (+ C_p), etc. For the Table A1 aircraft this gives the paper's listed
// terms, e.g. F11 = Izz S b^2 C_Lp~ qbar / (2 D1 V) + ..., F21 = (2 Ixz p + (Izz - Ixx) r) / Iyy
// (A21p, A21r), F22 = S c^2 C_Mq~ qbar / (2 V Iyy) (A22qbar). Tested against finite differences.
Eigen::Matrix3d TurnRateModel::jacobian(const Eigen::Vector3d& w, const AirInput& air) const {
  const model::AircraftParams& P = params_.aircraft;
  const double V = std::max(air.airspeed_mps, params_.min_airspeed_mps);
  const double b_over_2V = P.span_m * 0.5 / V;
  const double c_over_2V = P.chord_m * 0.5 / V;
  const double qbar_S = 0.5 * P.air_density_kgpm3 * air.airspeed_mps * air.airspeed_mps *
                        P.wing_area_m2 * params_.torque_factor;
  Eigen::Matrix3d dGamma;
  dGamma.row(0) = (qbar_S * P.span_m) * coefficient_rate_gradient(P.Cl, b_over_2V, c_over_2V);
  dGamma.row(1) = (qbar_S * P.chord_m) * coefficient_rate_gradient(P.Cm, b_over_2V, c_over_2V);
  dGamma.row(2) = (qbar_S * P.span_m) * coefficient_rate_gradient(P.Cn, b_over_2V, c_over_2V);
  return inertia_inv_ * (dGamma - skew(w) * inertia_ + skew(inertia_ * w));
}

}  // namespace fdisim::diagnosis::smac_fdi
