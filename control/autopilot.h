// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "fields/field.h"
#include "model/surface_vector.h"

namespace fdisim::control {

/// What the autopilot holds.
struct AutopilotReference {
  double airspeed_mps = 30.0;  ///< [m/s]
  double altitude_m = 100.0;   ///< [m]
  double heading_rad = 0.0;    ///< [rad]
};

/// What the autopilot measures (a subset of the sensor readings; the component maps them).
struct AutopilotMeasurement {
  Eigen::Vector3d omega_B_radps = Eigen::Vector3d::Zero();  ///< p, q, r [rad/s]
  Eigen::Vector3d euler_rad = Eigen::Vector3d::Zero();      ///< roll, pitch, yaw [rad]
  double airspeed_mps = 0.0;                                ///< [m/s]
  double altitude_m = 0.0;                                  ///< [m]
  double beta_rad = 0.0;                                    ///< [rad]
  /// Specific force, B [m/s^2]; only a_y is used, and only with a lateral-accel gain > 0.
  Eigen::Vector3d accel_B_mps2 = Eigen::Vector3d::Zero();
};

/// How one surface is allocated: its group and its moment effectiveness (from the aircraft file).
struct AllocatedSurface {
  std::string name;
  std::string
      group;  ///< "aileron" (roll, differential), "elevator" (pitch, symmetric), "rudder" (yaw)
  double dCl = 0.0;  ///< [1/rad]
  double dCm = 0.0;  ///< [1/rad]
  double dCn = 0.0;  ///< [1/rad]
  double min_rad = -0.35;
  double max_rad = 0.35;
};

/// The tuning set. Defaults are tuned for the SMAC-FDI aircraft (deploy/aircraft/smac-fdi.yaml)
/// at 30 m/s, 200 Hz, with the sensor noise of SMAC-FDI Table 1. The moment loops demand
/// non-dimensional moment coefficients (Cl, Cm, Cn), so their gains do not depend on how many
/// surfaces share an axis; at 30 m/s one unit of Cl, Cm, Cn is about 1200, 53 and 272 rad/s^2.
/// Every integrator is clamped to +-its `*_limit` (its authority) and also frozen while its
/// output is saturated in the direction it would push (anti-windup).
struct AutopilotGains {
  // Measurement filters: first-order low-pass, time constant [s]; 0 passes the sample through.
  double tau_gyro_s = 0.04;      ///< p, q, r: gyro noise (0.08 rad/s) x 0.25 for 14 deg lag at 1 Hz
  double tau_attitude_s = 0.04;  ///< roll, pitch
  double tau_heading_s = 0.5;    ///< yaw: the heading loop is slow, its noise need not pass
  double tau_altitude_s = 0.2;   ///< 0.5 m noise x 0.11, negligible lag at the 0.25 rad/s loop
  double tau_airspeed_s = 2.0;   ///< the 5 m/s pitot noise must not reach the throttle
  double tau_yaw_washout_s = 1.0;  ///< yaw damper washout: a steady turn rate is not opposed

  // Airspeed -> throttle (PI), on top of the trim throttle. Low: drag already gives speed
  // stability (tau ~ 9 s), and any more gain turns filtered pitot noise into speed error.
  double k_airspeed = 0.03;       ///< [1/(m/s)] throttle per airspeed error (3 N per m/s)
  double ki_airspeed = 0.003;     ///< [1/(m s)]
  double i_airspeed_limit = 0.5;  ///< [-] throttle authority of the integrator

  // Altitude -> pitch-angle command (PI), on top of the trim pitch: h_dot ~ V theta gives
  // s^2 + V k s + V ki, wn 0.25 rad/s, zeta 1.2 at 30 m/s.
  double k_altitude = 0.02;           ///< [rad/m]
  double ki_altitude = 0.002;         ///< [rad/(m s)]
  double i_altitude_limit = 0.15;     ///< [rad]
  double pitch_cmd_limit_rad = 0.25;  ///< |theta_cmd - trim pitch| [rad]

  // Pitch angle -> pitch-moment demand (PI + rate damping). 1 Cm ~ 53 rad/s^2: k_pitch adds
  // 42 rad/s^2 per rad of stiffness to the short period, k_pitch_rate 4.2 1/s to M_q ~ -5.
  double k_pitch = 0.8;        ///< [1/rad] Cm per rad of pitch error
  double ki_pitch = 0.3;       ///< [1/(rad s)] takes up a stuck elevator in a few seconds
  double k_pitch_rate = 0.08;  ///< [s/rad] Cm per rad/s of q
  double i_pitch_limit = 0.1;  ///< [-] Cm (about 10 deg of both elevators)

  // Heading -> bank-angle command (PI): psi_dot ~ g/V phi gives wn 0.26 rad/s, zeta 1.3.
  double k_heading = 2.0;            ///< [rad/rad]
  double ki_heading = 0.2;           ///< [1/s] holds the steady bank a stuck rudder needs
  double i_heading_limit = 0.15;     ///< [rad] steady bank the integrator may hold
  double bank_cmd_limit_rad = 0.35;  ///< |phi_cmd| [rad]

  // Bank angle -> roll-moment demand (PI + rate damping). 1 Cl ~ 1200 rad/s^2, L_p ~ -12 1/s:
  // k_roll_rate adds 7 1/s of damping, k_roll gives wn ~ 11 rad/s, zeta ~ 0.9.
  double k_roll = 0.1;         ///< [1/rad] Cl per rad of bank error
  double ki_roll = 0.1;        ///< [1/(rad s)] zero at 1 rad/s: takes up a stuck aileron
  double k_roll_rate = 0.006;  ///< [s/rad] Cl per rad/s of p
  double i_roll_limit = 0.01;  ///< [-] Cl (about 8 deg of differential aileron)

  // Yaw damper and sideslip -> yaw-moment demand. 1 Cn ~ 272 rad/s^2 (N_dr 14.5, N_beta 23.6).
  double k_yaw_rate = 0.01;   ///< [s/rad] Cn per rad/s of washed-out r: +2.7 1/s to N_r ~ -3
  double ki_sideslip = 0.02;  ///< [1/(rad s)] Cn per rad s of beta; filters the 0.049 rad vane
  double i_sideslip_limit = 0.005;  ///< [-] Cn (about 5 deg of rudder)
  // Proportional sideslip from the lateral accelerometer, off by default (0). Without a rudder
  // side force a_y = qbar S C_Ybeta beta / m (SMAC-FDI aircraft at 30 m/s: -15 m/s^2 per rad),
  // so a_y is a sideslip reading with ~0.4 deg of noise for 0.1 m/s^2 (the vane: 2.8 deg), and
  // -k_lateral_accel a_y is a sideslip stiffness the vane's noise would not allow. It raises the
  // dutch-roll frequency; with the filter's lag it also takes damping (measured on the SMAC-FDI
  // aircraft: k 0.04 with tau 0.1 s and the default yaw damper oscillates; so does the integral
  // from ki_lateral_accel 0.02 on). README, SMAC-FDI, "The yaw loop".
  double k_lateral_accel = 0.0;      ///< [s^2/m] Cn per m/s^2 of -a_y (filtered)
  double ki_lateral_accel = 0.0;     ///< [s/m] Cn per m/s of integrated -a_y (into i_sideslip)
  double tau_lateral_accel_s = 0.1;  ///< a_y low-pass [s]
};

/// The table of AutopilotGains (fields/field.h), in declaration order: the validation, the
/// scenario's `components.autopilot.gains` and its docs share it. Numbers >= 0, the two command
/// limits > 0.
template <class V>
void visit_fields(V& v, AutopilotGains& g) {
  v.field({"tau_gyro_s", "s", "p, q, r filter time constant", fields::non_negative()},
          g.tau_gyro_s);
  v.field({"tau_attitude_s", "s", "roll, pitch filter time constant", fields::non_negative()},
          g.tau_attitude_s);
  v.field({"tau_heading_s", "s", "yaw filter time constant", fields::non_negative()},
          g.tau_heading_s);
  v.field({"tau_altitude_s", "s", "altitude filter time constant", fields::non_negative()},
          g.tau_altitude_s);
  v.field({"tau_airspeed_s", "s", "airspeed filter time constant", fields::non_negative()},
          g.tau_airspeed_s);
  v.field({"tau_yaw_washout_s", "s", "yaw damper washout time constant", fields::non_negative()},
          g.tau_yaw_washout_s);
  v.field({"k_airspeed", "1/(m/s)", "throttle per airspeed error", fields::non_negative()},
          g.k_airspeed);
  v.field({"ki_airspeed", "1/(m s)", "airspeed integral gain", fields::non_negative()},
          g.ki_airspeed);
  v.field({"i_airspeed_limit", "", "throttle authority of the airspeed integrator",
           fields::non_negative()},
          g.i_airspeed_limit);
  v.field({"k_altitude", "rad/m", "pitch command per altitude error", fields::non_negative()},
          g.k_altitude);
  v.field({"ki_altitude", "rad/(m s)", "altitude integral gain", fields::non_negative()},
          g.ki_altitude);
  v.field({"i_altitude_limit", "rad", "pitch authority of the altitude integrator",
           fields::non_negative()},
          g.i_altitude_limit);
  v.field({"pitch_cmd_limit_rad", "rad", "|theta_cmd - trim pitch| limit", fields::positive()},
          g.pitch_cmd_limit_rad);
  v.field({"k_pitch", "1/rad", "Cm per rad of pitch error", fields::non_negative()}, g.k_pitch);
  v.field({"ki_pitch", "1/(rad s)", "pitch integral gain", fields::non_negative()}, g.ki_pitch);
  v.field({"k_pitch_rate", "s/rad", "Cm per rad/s of q", fields::non_negative()}, g.k_pitch_rate);
  v.field({"i_pitch_limit", "", "Cm authority of the pitch integrator", fields::non_negative()},
          g.i_pitch_limit);
  v.field({"k_heading", "rad/rad", "bank command per heading error", fields::non_negative()},
          g.k_heading);
  v.field({"ki_heading", "1/s", "heading integral gain", fields::non_negative()}, g.ki_heading);
  v.field({"i_heading_limit", "rad", "bank authority of the heading integrator",
           fields::non_negative()},
          g.i_heading_limit);
  v.field({"bank_cmd_limit_rad", "rad", "|phi_cmd| limit", fields::positive()},
          g.bank_cmd_limit_rad);
  v.field({"k_roll", "1/rad", "Cl per rad of bank error", fields::non_negative()}, g.k_roll);
  v.field({"ki_roll", "1/(rad s)", "roll integral gain", fields::non_negative()}, g.ki_roll);
  v.field({"k_roll_rate", "s/rad", "Cl per rad/s of p", fields::non_negative()}, g.k_roll_rate);
  v.field({"i_roll_limit", "", "Cl authority of the roll integrator", fields::non_negative()},
          g.i_roll_limit);
  v.field({"k_yaw_rate", "s/rad", "Cn per rad/s of washed-out r", fields::non_negative()},
          g.k_yaw_rate);
  v.field({"ki_sideslip", "1/(rad s)", "Cn per rad s of the vane's beta", fields::non_negative()},
          g.ki_sideslip);
  v.field(
      {"i_sideslip_limit", "", "Cn authority of the sideslip integrator", fields::non_negative()},
      g.i_sideslip_limit);
  v.field({"k_lateral_accel", "s^2/m", "Cn per m/s^2 of -a_y; 0: off", fields::non_negative()},
          g.k_lateral_accel);
  v.field(
      {"ki_lateral_accel", "s/m", "Cn per m/s of integrated -a_y; 0: off", fields::non_negative()},
      g.ki_lateral_accel);
  v.field({"tau_lateral_accel_s", "s", "a_y filter time constant", fields::non_negative()},
          g.tau_lateral_accel_s);
}

template <class V>
void visit_fields(V& v, AutopilotReference& r) {
  v.field({"airspeed_mps", "m/s", "airspeed held", fields::positive()}, r.airspeed_mps);
  v.field({"altitude_m", "m", "altitude held"}, r.altitude_m);
  v.field(fields::Field{"heading_deg", "deg", "heading held", fields::in_range(-360, 360)}.scaled(
              3.14159265358979323846 / 180.0),
          r.heading_rad);
}

/// Cascaded airspeed/altitude/heading hold with an allocator over redundant surfaces.
/// Loops: airspeed -> throttle (PI); altitude -> pitch angle (PI) -> pitch rate damping ->
/// pitch-moment demand; heading -> bank angle (PI, limited) -> roll rate damping ->
/// roll-moment demand; yaw damper (washed-out r) and sideslip -> yaw-moment demand.
/// Allocation: each axis demand is spread over its group, each surface deflected in the
/// sense of its own effectiveness and in proportion to it, on top of the trim deflections.
///
/// Allocation, per group G with axis coefficient c (Cl for "aileron", Cm for "elevator", Cn for
/// "rudder") and demand u: delta_i = trim_i + u * dc_i / sum_{j in G} dc_j^2, the minimum-norm
/// solution of sum_i dc_i (delta_i - trim_i) = u, then clamped to [min_i, max_i]. With the
/// SMAC-FDI surfaces (Table A1: C_La1 = -C_La2 with C_Ma1 = C_Ma2, C_Me1 = C_Me2 with
/// C_Le1 = -C_Le2) the ailerons move differentially and the elevators symmetrically, so a
/// roll demand makes no pitching moment and a pitch demand no rolling moment.
///
/// Time is the step count: every step is dt_s long; no clock is read. step() does not
/// allocate and does not throw: a non-finite measurement channel is ignored (its filter
/// holds) and counted in State::rejected_samples. A surface that does not follow its command
/// (stuck) is compensated by the others of its group through the integrators (SMAC-FDI Section 3.4
/// relies on this).
class Autopilot {
 public:
  struct Params {
    double dt_s = 0.005;  ///< the autopilot's own step [s]
    AutopilotReference reference;
    AutopilotGains gains;
    std::vector<AllocatedSurface> surfaces;    ///< aircraft order
    model::SurfaceVector trim_deflection_rad;  ///< feed-forward deflections
    double trim_throttle = 0.0;                ///< feed-forward throttle [-]
    double trim_pitch_rad = 0.0;  ///< feed-forward pitch angle (trim alpha in level flight) [rad]
  };

  struct Output {
    model::SurfaceVector command_rad;  ///< one per surface [rad], within limits
    double throttle_cmd = 0.0;         ///< [0, 1]
  };

  /// Everything the autopilot remembers between steps (reachable for tests and recording).
  struct State {
    std::int64_t steps = 0;             ///< steps taken; filters are seeded on the first one
    std::int64_t rejected_samples = 0;  ///< non-finite measurement channels ignored (held)
    Eigen::Vector3d omega_f_radps = Eigen::Vector3d::Zero();  ///< filtered p, q, r
    Eigen::Vector3d euler_f_rad = Eigen::Vector3d::Zero();    ///< filtered roll, pitch, yaw
    double altitude_f_m = 0.0;
    double airspeed_f_mps = 0.0;
    double r_lowpass_radps = 0.0;       ///< washout state: r - r_lowpass is the washed-out yaw rate
    double lateral_accel_f_mps2 = 0.0;  ///< filtered a_y (only with a lateral-accel gain > 0)
    double i_airspeed = 0.0;            ///< [-] throttle
    double i_altitude_rad = 0.0;        ///< [rad] pitch command
    double i_pitch = 0.0;               ///< [-] Cm
    double i_heading_rad = 0.0;         ///< [rad] bank command
    double i_roll = 0.0;                ///< [-] Cl
    double i_sideslip = 0.0;            ///< [-] Cn
    Eigen::Vector3d moment_demand = Eigen::Vector3d::Zero();  ///< last Cl, Cm, Cn demands [-]
  };

  /// Which surfaces the allocator may use: bit i set = surface i (aircraft order) available.
  using SurfaceMask = std::uint32_t;
  static constexpr SurfaceMask kAllSurfaces = ~SurfaceMask{0};

  explicit Autopilot(Params params);  // validates; throws std::invalid_argument

  /// One step. `available` (reconfiguration, docs/SCENARIO.md "Swapping diagnosers"): an
  /// unavailable surface is commanded to its trim deflection and its group's demand is
  /// allocated over the others alone (minimum norm over the available ones, same formula);
  /// a group with no available effective surface keeps all of its surfaces. With every
  /// surface available the result is bit-identical to the allocation without a mask.
  Output step(const AutopilotMeasurement& y, SurfaceMask available = kAllSurfaces);

  const Params& params() const { return params_; }
  const State& state() const { return state_; }

  /// Axis demand -> deflections: trim + allocation, clamped. Pure; used by step().
  /// `moment_demand` is (Cl, Cm, Cn) [-]. Writes `command_rad` (resized to the surface count).
  void allocate(const Eigen::Vector3d& moment_demand, model::SurfaceVector& command_rad,
                SurfaceMask available = kAllSurfaces) const;

 private:
  enum Axis : int { kRoll = 0, kPitch = 1, kYaw = 2 };
  /// Per axis: a surface of the group is clamped where a larger (high) or smaller (low)
  /// demand would push it further.
  struct Saturation {
    std::array<bool, 3> high{};
    std::array<bool, 3> low{};
  };
  void allocate(const Eigen::Vector3d& moment_demand, model::SurfaceVector& command_rad,
                SurfaceMask available, Saturation* saturation) const;

  Params params_;
  State state_;
  int n_surfaces_ = 0;
  std::array<int, model::kMaxSurfaces> axis_{};              ///< group of each surface, as an axis
  std::array<double, model::kMaxSurfaces> alloc_gain_{};     ///< dc_i / sum dc_j^2 [rad]
  std::array<double, model::kMaxSurfaces> effectiveness_{};  ///< dc_i of its axis [1/rad]
  // Low-pass gains 1 - exp(-dt / tau), fixed at construction.
  double a_gyro_ = 1.0, a_attitude_ = 1.0, a_heading_ = 1.0, a_altitude_ = 1.0, a_airspeed_ = 1.0,
         a_washout_ = 1.0, a_lateral_accel_ = 1.0;
};

}  // namespace fdisim::control
