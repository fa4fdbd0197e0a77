// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace fdisim::model {

/// A non-dimensional aerodynamic coefficient as a sum of terms (SMAC-FDI Eq. 2 and the
/// expressions below it; Rupp Eq. A.10-A.11 for the polynomial and dimensional-rate terms).
/// C = constant + alpha*a + alpha2*a^2 + alpha3*a^3 + alpha4*a^4 + beta*b + abs_beta*|b|
///   + p_hat*p~ + q_hat*q~ + r_hat*r~ + p*p + q*q + r*r
/// with p~ = b p / (2 V), q~ = c q / (2 V), r~ = b r / (2 V) (SMAC-FDI, below Eq. 2).
struct CoefficientTerms {
  double constant = 0.0;  ///< [-]
  double alpha = 0.0;     ///< [1/rad]
  double alpha2 = 0.0;    ///< [1/rad^2]
  double alpha3 = 0.0;    ///< [1/rad^3]
  double alpha4 = 0.0;    ///< [1/rad^4]
  double beta = 0.0;      ///< [1/rad]
  double abs_beta = 0.0;  ///< [1/rad], multiplies |beta|
  double p_hat = 0.0;     ///< [-], per non-dimensional roll rate
  double q_hat = 0.0;     ///< [-], per non-dimensional pitch rate
  double r_hat = 0.0;     ///< [-], per non-dimensional yaw rate
  double p = 0.0;         ///< [s/rad], per dimensional roll rate
  double q = 0.0;         ///< [s/rad]
  double r = 0.0;         ///< [s/rad]
};

/// Which axes the force coefficients CX, CY, CZ are resolved in.
enum class ForceAxes {
  body,  ///< CX, CY, CZ along body x, y, z (SMAC-FDI Table A1: C_X1, C_Xalpha, C_Z1, ...)
  wind,  ///< CX = drag, CY = side force, CZ = lift, rotated by alpha, beta (Rupp Eq. 5.4, 5.7)
};

/// One control surface: its effect on each coefficient and its actuator.
struct SurfaceParams {
  std::string name;        ///< unique, e.g. "aileron1"
  std::string group;       ///< "aileron", "elevator" or "rudder": how the autopilot allocates it
  double dCX = 0.0;        ///< [1/rad]
  double dCY = 0.0;        ///< [1/rad]
  double dCZ = 0.0;        ///< [1/rad]
  double dCl = 0.0;        ///< [1/rad] rolling moment
  double dCm = 0.0;        ///< [1/rad] pitching moment
  double dCn = 0.0;        ///< [1/rad] yawing moment
  double min_rad = -0.35;  ///< position limit [rad]
  double max_rad = 0.35;   ///< position limit [rad]
  double rate_limit_radps = 5.0;  ///< |d delta/dt| limit [rad/s]
  double time_constant_s = 0.02;  ///< first-order lag of the actuator [s]
};

/// Thrust along body x: T = throttle * max_thrust_N, throttle in [0, 1] after a first-order lag.
struct ThrustParams {
  double max_thrust_N = 100.0;   ///< [N]
  double time_constant_s = 0.2;  ///< [s]
};

/// A redundant copy of a surface (Rupp sec. 5.2, Eq. 5.15-5.16: xi_red = c_1 xi_1 + ... +
/// c_m xi_m): same group and actuator, every dC* term times `efficiency` (c_i > 0).
SurfaceParams cloned_surface(const SurfaceParams& source, std::string name, double efficiency);

/// Everything the plant needs to know about one aircraft. Filled from a file in deploy/aircraft/.
struct AircraftParams {
  std::string name;
  double mass_kg = 0.0;                                      ///< [kg]
  Eigen::Matrix3d inertia_B_kgm2 = Eigen::Matrix3d::Zero();  ///< full inertia, body axes [kg m^2]
  double wing_area_m2 = 0.0;                                 ///< S [m^2]
  double span_m = 0.0;                                       ///< b [m]
  double chord_m = 0.0;                                      ///< c-bar [m]
  double air_density_kgpm3 = 1.225;                          ///< rho, constant [kg/m^3]
  double gravity_mps2 = 9.81;                                ///< g [m/s^2]
  ForceAxes force_axes = ForceAxes::body;
  CoefficientTerms CX, CY, CZ;  ///< force coefficients (axes per force_axes)
  CoefficientTerms Cl, Cm, Cn;  ///< moment coefficients, body axes
  std::vector<SurfaceParams> surfaces;
  ThrustParams thrust;

  /// Throws std::invalid_argument naming the field when a value is out of range
  /// (non-positive mass or geometry, inertia not symmetric positive definite, no surfaces,
  /// more than kMaxSurfaces, duplicate names, min >= max, non-positive rates or lags).
  void validate() const;

  /// Index of the surface with this name, or -1.
  int surface_index(const std::string& name) const;
};

}  // namespace fdisim::model
