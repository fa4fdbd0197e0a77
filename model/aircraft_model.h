// SPDX-License-Identifier: MIT
#pragma once

#include "model/aircraft_params.h"
#include "model/rigid_body_state.h"
#include "model/surface_vector.h"

namespace fdisim::model {

/// Air-relative quantities derived from the state and the wind.
struct AirData {
  double airspeed_mps = 0.0;         ///< V_T [m/s]
  double alpha_rad = 0.0;            ///< atan2(w_a, u_a) [rad]
  double beta_rad = 0.0;             ///< asin(v_a / V_T) [rad]
  double dynamic_pressure_Pa = 0.0;  ///< 0.5 rho V_T^2 [Pa]
};

/// Forces and moments acting on the aircraft, body axes.
struct ForcesMoments {
  Eigen::Vector3d aero_force_B_N = Eigen::Vector3d::Zero();    ///< [N]
  Eigen::Vector3d thrust_force_B_N = Eigen::Vector3d::Zero();  ///< [N]
  Eigen::Vector3d moment_B_Nm = Eigen::Vector3d::Zero();       ///< L, M, N [N m]
};

/// What the airframe sees at an instant: surface positions and thrust setting.
struct ControlState {
  SurfaceVector deflection_rad;  ///< one per surface in AircraftParams order [rad]
  double throttle = 0.0;         ///< [0, 1]
  /// Per-surface multiplier on its aerodynamic effect (1 = healthy). Used by fault modes
  /// (floating, loss of effectiveness) in later issues; empty means all ones.
  SurfaceVector effectiveness;
};

/// The nonlinear 6-DOF equations of motion: pure functions of state, controls and wind.
/// Rotational dynamics: SMAC-FDI Eq. (1), omega_dot = I^-1 (Gamma - omega x I omega),
/// with the full inertia matrix. Translational: v_dot = F/m - omega x v (body axes).
/// Quaternion kinematics: q_dot = 1/2 q (0, omega) (Rupp Eq. 5.12).
class AircraftModel {
 public:
  explicit AircraftModel(AircraftParams params);  // validates

  const AircraftParams& params() const { return params_; }

  AirData air_data(const RigidBodyState& x, const Eigen::Vector3d& wind_N_mps) const;
  /// turbulence_rates_B_radps: the rotational turbulence p_g, q_g, r_g (MIL-F-8785C); the
  /// rate-damping terms see omega - omega_g, the rigid body omega. Zero: still air.
  ForcesMoments forces_moments(
      const RigidBodyState& x, const ControlState& u, const AirData& air,
      const Eigen::Vector3d& turbulence_rates_B_radps = Eigen::Vector3d::Zero()) const;
  RigidBodyDerivative derivative(
      const RigidBodyState& x, const ControlState& u, const Eigen::Vector3d& wind_N_mps,
      const Eigen::Vector3d& turbulence_rates_B_radps = Eigen::Vector3d::Zero()) const;
  /// Specific force (non-gravitational acceleration) in B, what an accelerometer at the
  /// centre of gravity measures [m/s^2].
  Eigen::Vector3d specific_force_B(const ForcesMoments& fm) const;

 private:
  AircraftParams params_;
  Eigen::Matrix3d inertia_inv_;
};

}  // namespace fdisim::model
