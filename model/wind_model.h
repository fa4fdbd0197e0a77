// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "model/dryden_filter.h"
#include "numerics/random.h"

namespace fdisim::model {

/// Dryden continuous turbulence, MIL-F-8785C section 3.7.2 (low altitude, h < 1000 ft).
struct DrydenParams {
  bool enabled = false;
  /// W20, mean wind speed 6 m (20 ft) above ground [m/s]; sets sigma_w = 0.1 W20
  /// (MIL-F-8785C 3.7.2.3). Light 15 kt = 7.7 m/s, moderate 30 kt = 15.4 m/s,
  /// severe 45 kt = 23.2 m/s. Ignored when explicit_intensity.
  double wind_speed_20ft_mps = 15.4;
  /// If true, sigma_mps and scale_length_m are used as given at every altitude instead of
  /// the low-altitude formulas of W20 and h.
  bool explicit_intensity = false;
  Eigen::Vector3d sigma_mps{1.0, 1.0, 1.0};            ///< sigma_u, sigma_v, sigma_w [m/s]
  Eigen::Vector3d scale_length_m{200.0, 200.0, 50.0};  ///< L_u, L_v, L_w [m]
  /// Wingspan b [m]: sets the p_g, q_g, r_g filters (MIL-F-8785C 3.7.2.2).
  double wingspan_m = 2.0;
};

/// Frame of a discrete gust's amplitude vector.
enum class GustFrame {
  kBody,  ///< body axes, as the SFDI paper's v_Bwind (rotates with the aircraft)
  kNed,   ///< fixed in NED
};

/// Shape of the 1-cosine gust past its peak, x the distance flown since the start.
enum class GustShape {
  kRampHold,    ///< A/2 (1 - cos(pi x / d)) for 0 <= x <= d, then A (MIL-F-8785C 3.7.5)
  kFullCosine,  ///< A/2 (1 - cos(pi x / d)) for 0 <= x <= 2d, then 0 (a "bump" back to calm)
};

/// Discrete 1-cosine gust, per axis, driven by the distance flown through the air.
struct GustParams {
  Eigen::Vector3d amplitude_mps = Eigen::Vector3d::Zero();  ///< V_m per axis, in `frame` [m/s]
  Eigen::Vector3d length_m{120.0, 120.0, 80.0};             ///< d_m per axis, > 0 [m]
  double start_s = 0.0;  ///< gust begins at step ceil(llround(start_s 1e9) / dt_ns) [s]
  GustFrame frame = GustFrame::kBody;
  GustShape shape = GustShape::kRampHold;
};

struct WindParams {
  Eigen::Vector3d constant_N_mps = Eigen::Vector3d::Zero();  ///< mean wind, NED [m/s]
  DrydenParams dryden;
  std::vector<GustParams> gusts;
  std::int64_t dt_ns = 5'000'000;  ///< base step [ns], > 0
  std::uint64_t seed =
      0;  ///< the block's numerics::RandomStream seed (numerics::derive_seed per component)
};

/// The wind at t_k = k dt. wind_N_mps enters the airframe as v_air_B = v_B - R_BN wind_N
/// (SFDI Eq. 1); the turbulence rates are the p_g, q_g, r_g of MIL-F-8785C, to be subtracted
/// from the body rates in the aerodynamic damping terms.
struct WindSample {
  std::int64_t step = 0;
  Eigen::Vector3d wind_N_mps = Eigen::Vector3d::Zero();  ///< constant + gusts + turbulence [m/s]
  Eigen::Vector3d gust_N_mps = Eigen::Vector3d::Zero();  ///< sum of discrete gusts, NED [m/s]
  Eigen::Vector3d linear_turbulence_B_mps = Eigen::Vector3d::Zero();   ///< u_g, v_g, w_g [m/s]
  Eigen::Vector3d turbulence_rates_B_radps = Eigen::Vector3d::Zero();  ///< p_g, q_g, r_g [rad/s]
  /// False when an input was not finite (it was then replaced: airspeed by 0, altitude by
  /// the 10 ft floor, attitude by identity) so that the state never becomes NaN.
  bool inputs_valid = true;
};

/// Turbulence intensity and scale lengths at an altitude (exposed for tests and recording).
struct DrydenIntensity {
  Eigen::Vector3d sigma_mps = Eigen::Vector3d::Zero();       ///< sigma_u, sigma_v, sigma_w [m/s]
  Eigen::Vector3d scale_length_m = Eigen::Vector3d::Zero();  ///< L_u, L_v, L_w [m]
  double sigma_p_radps = 0.0;  ///< rms of p_g, from the MIL-F-8785C Phi_p [rad/s]
};

/// The wind block: constant wind + discrete 1-cosine gusts + Dryden turbulence.
///
/// Step contract: step(k, ...) returns the wind at t_k. The first call (any k) starts the
/// turbulence in its stationary distribution; every later call must have k = previous + 1.
/// The turbulence is advanced from t_{k-1} to t_k with the airspeed and altitude given,
/// held over the step (frozen field, distance V dt); it is generated in body axes and
/// rotated to NED with q_NB. Gusts follow the distance flown (trapezoid on the airspeeds of
/// successive calls). Per step with turbulence enabled the block draws exactly six normals
/// in the order n_u, n_v1, n_v2, n_w1, n_w2, n_p (first call included); disabled, none.
/// See docs/WIND.md.
class WindModel {
 public:
  explicit WindModel(WindParams params);  // validates; throws std::invalid_argument

  /// altitude_m is height above ground [m]; airspeed_mps the true airspeed [m/s] (< 0 is
  /// taken as 0); q_NB the attitude (v_N = q_NB v_B). Does not allocate.
  const WindSample& step(std::int64_t k, double altitude_m, double airspeed_mps,
                         const Eigen::Quaterniond& q_NB);

  /// Intensity, scale lengths and sigma_p used at an altitude [m] (clamped to 10..1000 ft
  /// in the low-altitude model).
  DrydenIntensity intensity(double altitude_m) const;

  const WindParams& params() const { return params_; }
  const WindSample& last() const { return out_; }
  /// The block's stream, for tests of the draw count and order.
  const numerics::RandomStream& random_stream() const { return random_; }

 private:
  struct GustState {
    std::int64_t start_step = 0;
    double start_distance_m = 0.0;
    bool started = false;
  };

  void step_turbulence(double altitude_m, double airspeed_mps, bool first);
  Eigen::Vector3d gust_value(const GustParams& g, double x_m) const;

  WindParams params_;
  double dt_s_;
  numerics::RandomStream random_;
  DrydenFirstOrder filter_u_;
  DrydenSecondOrder filter_v_;
  DrydenSecondOrder filter_w_;
  DrydenFirstOrder filter_p_;
  LaggedDerivative derivative_q_;
  LaggedDerivative derivative_r_;
  std::vector<GustState> gust_states_;
  double distance_m_ = 0.0;  ///< distance flown through the air since the first call [m]
  double last_airspeed_mps_ = 0.0;
  bool started_ = false;
  WindSample out_;
};

}  // namespace fdisim::model
