// SPDX-License-Identifier: MIT
#pragma once

#include <Eigen/Core>

#include "model/aircraft_params.h"
#include "model/surface_vector.h"

namespace fdisim::diagnosis::smac_fdi {

/// Air data the diagnoser's moment model needs (measured, so noisy).
struct AirInput {
  double airspeed_mps = 0.0;  ///< V_T [m/s]
  double alpha_rad = 0.0;     ///< [rad]
  double beta_rad = 0.0;      ///< [rad]
};

/// The diagnoser's model of the turn-rate dynamics, SMAC-FDI Eq. (1) with the moments of
/// Eq. (2) and the linear coefficient expressions below it, built from the same
/// model::AircraftParams the plant uses (Table A1 for the SMAC-FDI aircraft). The model's
/// torques are scaled by `torque_factor` (Sec. 4: 0.75, a 25% underestimation), the plant keeps
/// the true values:
///   omega_dot = f(omega, u) = I^-1 (k Gamma(omega, air, delta) - omega x I omega).
/// Every term of model::CoefficientTerms is evaluated, so with k = 1 this is exactly the
/// plant's rotational dynamics.
class TurnRateModel {
 public:
  struct Params {
    model::AircraftParams aircraft;
    double torque_factor = 0.75;    ///< k, multiplies L, M, N [-], > 0
    double min_airspeed_mps = 1.0;  ///< V_T used is max(V_T, this): guards b/(2 V) [m/s], > 0
  };

  explicit TurnRateModel(Params params);  // validates; throws std::invalid_argument

  /// k [L, M, N] in body axes [N m].
  Eigen::Vector3d moment_B_Nm(const Eigen::Vector3d& omega_B_radps, const AirInput& air,
                              const model::SurfaceVector& deflection_rad) const;
  /// f(omega, u) of Eq. (1) [rad/s^2].
  Eigen::Vector3d omega_dot(const Eigen::Vector3d& omega_B_radps, const AirInput& air,
                            const model::SurfaceVector& deflection_rad) const;
  /// F = df/domega (SMAC-FDI Sec. 3.1.2, derived here; see the .cpp).
  Eigen::Matrix3d jacobian(const Eigen::Vector3d& omega_B_radps, const AirInput& air) const;

  const Params& params() const { return params_; }
  int surface_count() const { return static_cast<int>(params_.aircraft.surfaces.size()); }

 private:
  Params params_;
  Eigen::Matrix3d inertia_;
  Eigen::Matrix3d inertia_inv_;
};

}  // namespace fdisim::diagnosis::smac_fdi
