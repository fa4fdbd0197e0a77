// SPDX-License-Identifier: MIT
#pragma once

#include "diagnosis/smac_fdi/smac_fdi.h"
#include "fields/field.h"
#include "model/aircraft_params.h"

namespace fdisim::diagnosis::smac_fdi {

/// AHE delay and threshold of the surfaces of one group.
struct GroupTuning {
  int lambda_steps = 1;                ///< [diagnoser steps]
  double lambda_threshold_rad = 0.01;  ///< [rad]
  /// Multiplies the watched signal: 1/(how much of delta_s the loop's reaction cancels at
  /// omega), for a loop that compensates the excitation only partially [-], > 0.
  double signal_gain = 1.0;
  /// Options (not in the paper: one excitation frequency, one f_i3, one test duration for
  /// all): the group's own excitation frequency [Hz], f_i3 [Hz] and isolator test_s [s];
  /// 0 = the scheme's (ExcitationGenerator omega_radps, ControllerTuning::f3_hz,
  /// FaultIsolator test_s). A frequency away from the 1 Hz the loop reacts to with the most
  /// noise: README, SMAC-FDI, "The yaw loop".
  double excitation_frequency_hz = 0.0;
  double f3_hz = 0.0;
  double test_s = 0.0;
  /// Option: the AHE's detector for the group (actuator_health_evaluator.h): Eq. (17)'s
  /// rectifier (the paper) or the coherent one, for a loop whose command is noisy.
  ActuatorHealthEvaluator::Detector ahe_detector = ActuatorHealthEvaluator::Detector::rectified;
};

/// Tuning that depends on the flight controller, per surface group. The defaults are measured
/// with this project's autopilot on the SMAC-FDI aircraft at 30 m/s, 50 Hz diagnoser, Table 1
/// noise, by `smac_fdi_lambda` (tests/diagnosis/smac_fdi/); see the README in this folder.
struct ControllerTuning {
  double f3_hz = 0.25;         ///< f_i3 of the AHE [Hz]
  double air_filter_hz = 0.5;  ///< ResidualGenerator::Params::air_filter_hz [Hz]
  /// The model's sideslip from the lateral accelerometer (ResidualGenerator::Params::
  /// beta_from_accel), not the vane. Measured (smac-fdi-paper-default-loop, fault-free, seed 1,
  /// 300 s):
  /// Table 1's vane noise alone puts Gamma2 up to 0.021 rad/s and is the largest noise of r~;
  /// with the accelerometer the fault-free Gamma2 drops from mean 0.0145 / max 0.035 to
  /// 0.0125 / 0.021, and the paper's Gamma2,thresh 0.025 holds (seeds 1-5, no false alarm).
  bool beta_from_accel = true;
  /// Gamma2,thresh [rad/s]: the paper's 0.025 (Remark 1). With the vane's beta it must be 0.04
  /// (fault-free maxima 0.035-0.037 per 300 s, 8-14 false alarms with 0.025).
  double gamma2_threshold_radps = 0.025;
  /// p~, q~, r~ group-selection thresholds [rad/s]. The paper's 0.03/0.2/0.5 never point at
  /// the elevator or rudder group here (a 2 deg elevator fault gives |LP1(q~)| ~ 0.06, a
  /// -1 deg rudder fault |LP1(r~)| ~ 0.013); these are about half the measured signatures.
  Eigen::Vector3d axis_threshold_radps = Eigen::Vector3d(0.03, 0.03, 0.012);
  // lambda and thresholds measured by `smac_fdi_lambda 2 0.25 1` (own command): healthy
  // Lambda mean 0.0105 / 0.0113, max 0.0134 / 0.0144; failed min 0.0189 / 0.0177. Rudder with
  // signal gain 2.5 (its loop cancels only ~40% of delta_s at 1 Hz): healthy max 0.0101,
  // failed min 0.0172.
  // The framework's Observation carries the autopilot's command of the previous base step, one
  // base step older than the phase-1 loop the AHE delays were found with: the elevators' lambda
  // grows from 7 to 8 diagnoser steps (smac_fdi_scenarios smac-fdi-paper 1 5: with 7, elevator2
  // is misisolated as elevator1 at seeds 1, 2, 4; with 8 right at all five). Ailerons: 4-6 alike.
  GroupTuning aileron{4, 0.016, 1.0};
  GroupTuning elevator{8, 0.016, 1.0};
  GroupTuning rudder{2, 0.0135, 2.5};
};

/// The paper's parameters (Sec. 3-4) for this aircraft: Table A1 model with torque factor 0.75,
/// Rv 0.1 I, Rw 2 I, x0 0, Sigma0 I, LP1/LP2 0.4 Hz, A = 2 deg, omega = 2 pi rad/s, 50 Hz;
/// what depends on the flight controller and the noise it leaves (Gamma2 and group-selection
/// thresholds, AHE lambda, thresholds and signal) from `tuning`.
/// Surfaces are grouped by model::SurfaceParams::group ("aileron" roll, "elevator" pitch,
/// "rudder" yaw); throws std::invalid_argument for another group name.
SmacFdi::Params smac_fdi_params(const model::AircraftParams& aircraft,
                                const ControllerTuning& tuning = ControllerTuning{});

/// The axis (0 roll, 1 pitch, 2 yaw) of a surface group name; throws for an unknown one.
int group_axis(const std::string& group);

template <class V>
void visit_fields(V& v, GroupTuning& g) {
  using fields::at_least;
  using fields::positive;
  v.field({"lambda_steps", "diagnoser steps",
           "AHE delay lambda (Eq. 17), found with smac_fdi_lambda", at_least(1)},
          g.lambda_steps);
  v.field({"lambda_threshold_rad", "rad",
           "Lambda_i,thresh: a tested surface whose Lambda_i stays above it is failed", positive()},
          g.lambda_threshold_rad);
  v.field({"signal_gain", "",
           "multiplies the watched command: 1 / the share of delta_s the loop cancels", positive()},
          g.signal_gain);
  v.field({"excitation_frequency_hz", "Hz",
           "the group's own excitation frequency; 0: excitation_frequency_hz", at_least(0)},
          g.excitation_frequency_hz);
  v.field({"ahe_f3_hz", "Hz", "the group's f_i3; 0: ahe_f3_hz", at_least(0)}, g.f3_hz);
  v.field({"test_s", "s", "the group's isolator test duration; 0: test_s", at_least(0)}, g.test_s);
  v.field({"ahe_detector", "", "the AHE's detector: Eq. (17)'s rectifier or the coherent one"},
          g.ahe_detector);
}

template <class V>
void visit_fields(V& v, ControllerTuning& t) {
  using fields::at_least;
  using fields::positive;
  v.field({"air_filter_hz", "Hz", "low-pass of V_T, alpha, beta before the model; 0: none",
           at_least(0)},
          t.air_filter_hz);
  v.field(fields::Field{"beta_source", "",
                        "the model's sideslip: the vane or the lateral accelerometer"}
              .named("vane", "accelerometer"),
          t.beta_from_accel);
  v.field({"gamma2_threshold_radps", "rad/s", "Gamma2,thresh (Remark 1)", positive()},
          t.gamma2_threshold_radps);
  v.field(fields::Field{"axis_threshold_radps", "rad/s",
                        "p~, q~, r~ group-selection thresholds on |LP1| (Sec. 3.5)", positive()}
              .list_of(3),
          t.axis_threshold_radps);
  v.field({"ahe_f3_hz", "Hz", "f_i3 of the AHE's low-pass", positive()}, t.f3_hz);
  v.group({"aileron", "", "AHE delay, threshold and options of the aileron group"}, t.aileron);
  v.group({"elevator", "", "the same for the elevator group"}, t.elevator);
  v.group({"rudder", "", "the same for the rudder group"}, t.rudder);
}

}  // namespace fdisim::diagnosis::smac_fdi
