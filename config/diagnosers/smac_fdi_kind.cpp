// SPDX-License-Identifier: MIT
// Kind `smac_fdi`: the single-model active FDI of Ducard (2015), diagnosis/smac_fdi/.
// Defaults are those of smac_fdi_params() (the paper's where this loop allows them; the
// deviations are measured in diagnosis/smac_fdi/README.md).
#include "config/diagnosers/smac_fdi_kind.h"

#include <stdexcept>
#include <string>

#include "config/config_error.h"
#include "diagnosis/smac_fdi/smac_fdi_diagnoser.h"
#include "diagnosis/smac_fdi/smac_fdi_setup.h"
#include "numerics/units.h"

namespace fdisim::config {
namespace {

namespace sf = diagnosis::smac_fdi;
using fdisim::numerics::kPi; using fdisim::numerics::kDegToRad;

sf::GroupTuning read_group(MapReader& params, const std::string& key, sf::GroupTuning g) {
  std::optional<MapReader> m = params.optional_map(key);
  if (!m) return g;
  g.lambda_steps = m->optional<int>("lambda_steps", g.lambda_steps, at_least(1));
  g.lambda_threshold_rad =
      m->optional<double>("lambda_threshold_rad", g.lambda_threshold_rad, positive());
  g.signal_gain = m->optional<double>("signal_gain", g.signal_gain, positive());
  // Options, 0 = the scheme's: the group's own excitation frequency, f_i3 and test duration.
  g.excitation_frequency_hz =
      m->optional<double>("excitation_frequency_hz", g.excitation_frequency_hz, at_least(0));
  g.f3_hz = m->optional<double>("ahe_f3_hz", g.f3_hz, at_least(0));
  g.test_s = m->optional<double>("test_s", g.test_s, at_least(0));
  using Detector = sf::ActuatorHealthEvaluator::Detector;
  const bool coherent = g.ahe_detector == Detector::coherent;
  g.ahe_detector = m->choice("ahe_detector", {"rectified", "coherent"},
                             coherent ? "coherent" : "rectified") == "coherent"
                       ? Detector::coherent
                       : Detector::rectified;
  m->finish();
  return g;
}

std::unique_ptr<diagnosis::Diagnoser> make_smac_fdi(MapReader& params,
                                                    const DiagnoserContext& context) {
  sf::ControllerTuning tuning;
  // The framework's Observation carries the autopilot's command of the previous base step, one
  // base step older than the phase-1 loop the AHE delays were found with: the elevators' lambda
  // grows from 7 to 8 diagnoser steps (smac_fdi_scenarios smac-fdi-paper 1 5: with 7, elevator2
  // is misisolated as elevator1 at seeds 1, 2, 4; with 8 right at all five). Ailerons: 4-6 alike.
  tuning.elevator.lambda_steps = 8;
  const double torque_factor = params.optional<double>("torque_factor", 0.75, positive());
  tuning.gamma2_threshold_radps =
      params.optional<double>("gamma2_threshold_radps", tuning.gamma2_threshold_radps, positive());
  const double adaptive_gain = params.optional<double>("adaptive_threshold_gain", 0.0, at_least(0));
  const double adaptive_hz = params.optional<double>("adaptive_threshold_hz", 0.01, positive());
  if (const std::vector<Value> axis = params.sequence("axis_threshold_radps"); !axis.empty()) {
    if (axis.size() != 3) params.value("axis_threshold_radps").fail("expected [p, q, r]");
    for (int i = 0; i < 3; ++i) {
      tuning.axis_threshold_radps[i] = axis[static_cast<std::size_t>(i)].as<double>(positive());
    }
  }
  tuning.air_filter_hz =
      params.optional<double>("air_filter_hz", tuning.air_filter_hz, at_least(0));
  tuning.f3_hz = params.optional<double>("ahe_f3_hz", tuning.f3_hz, positive());
  tuning.signal = params.choice("ahe_signal", {"own_command", "group_equivalent"}, "own_command") ==
                          "group_equivalent"
                      ? sf::AheSignal::group_equivalent
                      : sf::AheSignal::own_command;
  tuning.aileron = read_group(params, "aileron", tuning.aileron);
  tuning.elevator = read_group(params, "elevator", tuning.elevator);
  tuning.rudder = read_group(params, "rudder", tuning.rudder);
  const double f1_hz = params.optional<double>("lp1_hz", 0.4, positive());
  const bool normalized = params.optional<bool>("normalized", false);
  const double norm_threshold = params.optional<double>("norm_threshold", 6.0, positive());
  const double norm_learn_hz = params.optional<double>("norm_learn_hz", 0.002, positive());
  const double norm_clip = params.optional<double>("norm_clip", 3.0, positive());
  const double norm_learn_below = params.optional<double>("norm_learn_below", 0.6, positive());
  const double norm_average_s = params.optional<double>("norm_average_s", 0.0, at_least(0));
  const double norm_floor = params.optional<double>("norm_floor_radps", 0.004, positive());
  const double release_fraction =
      params.optional<double>("release_fraction", 1.0, in_range(0.0, 1.0));
  const int lp1_order = params.optional<int>("lp1_order", 1, at_least(1));
  tuning.beta_from_accel =
      params.choice("beta_source", {"vane", "accelerometer"},
                    tuning.beta_from_accel ? "accelerometer" : "vane") == "accelerometer";
  const double f2_hz = params.optional<double>("lp2_hz", 0.4, positive());
  const double arm_s = params.optional<double>("arm_s", 2.0, at_least(0));
  const double amplitude_deg =
      params.optional<double>("excitation_amplitude_deg", 2.0, at_least(0));
  const double frequency_hz = params.optional<double>("excitation_frequency_hz", 1.0, positive());
  sf::FaultIsolator::Params iso_defaults;
  const double settle_s = params.optional<double>("settle_s", iso_defaults.settle_s, at_least(0));
  const double confirm_s =
      params.optional<double>("confirm_s", iso_defaults.confirm_s, at_least(0));
  const double test_s = params.optional<double>("test_s", iso_defaults.test_s, positive());
  const double abort_s = params.optional<double>("abort_s", iso_defaults.abort_s, at_least(0));
  const double clear_s = params.optional<double>("clear_s", iso_defaults.clear_s, at_least(0));
  // Declare only while the alarm is high (option, phase 8; fault_isolator.h).
  const bool declare_needs_alarm =
      params.optional<bool>("declare_needs_alarm", iso_defaults.declare_needs_alarm);
  // Health evaluation: the paper's AHE Lambda (default) or the lock-in option (README).
  const bool lock_in = params.choice("health", {"lambda", "lock_in"}, "lambda") == "lock_in";
  sf::LockInHealthEvaluator::Params li;
  li.settle_s = params.optional<double>("lockin_settle_s", li.settle_s, at_least(0));
  li.min_blocks = params.optional<int>("lockin_min_blocks", li.min_blocks, at_least(2));
  li.max_blocks = params.optional<int>("lockin_max_blocks", li.max_blocks, at_least(2));
  li.failed_fraction =
      params.optional<double>("lockin_failed_fraction", li.failed_fraction, positive());
  li.z = params.optional<double>("lockin_z", li.z, positive());
  li.partner_ridge = params.optional<double>("lockin_partner_ridge", li.partner_ridge, at_least(0));
  const double lockin_test_s =
      params.optional<double>("lockin_test_s", iso_defaults.verdict_test_s, positive());
  params.finish();

  sf::SmacFdi::Params p;
  try {
    p = sf::smac_fdi_params(context.scenario.aircraft, tuning);
  } catch (const std::invalid_argument& e) {
    params.fail(e.what());  // e.g. a surface group SMAC-FDI does not know
  }
  p.dt_s = static_cast<double>(context.dt_ns()) * 1e-9;
  p.residual.model.torque_factor = torque_factor;
  p.detector.f1_hz = f1_hz;
  p.detector.lp1_order = lp1_order;
  p.detector.normalized = normalized;
  p.detector.norm_threshold = norm_threshold;
  p.detector.norm_floor_radps = norm_floor;
  p.detector.norm_learn_hz = norm_learn_hz;
  p.detector.norm_clip = norm_clip;
  p.detector.norm_learn_below = norm_learn_below;
  p.detector.norm_average_s = norm_average_s;
  p.detector.release_fraction = release_fraction;
  p.detector.f2_hz = f2_hz;
  p.detector.arm_s = arm_s;
  p.detector.adaptive_gain = adaptive_gain;
  p.detector.adaptive_f_hz = adaptive_hz;
  p.excitation.amplitude_rad = amplitude_deg * kDegToRad;
  p.excitation.omega_radps = 2.0 * kPi * frequency_hz;
  p.isolator.settle_s = settle_s;
  p.isolator.confirm_s = confirm_s;
  p.isolator.test_s = test_s;
  p.isolator.abort_s = abort_s;
  p.isolator.clear_s = clear_s;
  p.isolator.declare_needs_alarm = declare_needs_alarm;
  p.use_lock_in = lock_in;
  p.lock_in = li;
  p.isolator.verdict_test_s = lockin_test_s;
  model::SurfaceVector initial =
      model::SurfaceVector::Zero(static_cast<int>(context.scenario.aircraft.surfaces.size()));
  if (context.trim != nullptr) initial = context.trim->deflection_rad;
  try {
    // Built at validation time too, so that inconsistent values fail when the file is loaded.
    auto d = std::make_unique<sf::SmacFdiDiagnoser>(std::move(p), initial);
    if (context.trim == nullptr) return nullptr;
    return d;
  } catch (const std::invalid_argument& e) {
    params.fail(e.what());
  }
}

}  // namespace

DiagnoserKind smac_fdi_kind() {
  DiagnoserKind k;
  k.kind = "smac_fdi";
  k.description = "SMAC-FDI (Ducard 2015): single-model EKF residuals, active actuator isolation";
  k.excites = true;
  k.make = make_smac_fdi;
  // Figs. 7-10: Gamma2 with its threshold (the fault flag and the isolator's verdict against
  // the truth are the framework's panels), the Lambda_i with their thresholds, the residuals
  // and the excitation. The five control signals are in surfaces.png.
  k.plots = {
      {"Gamma2 [rad/s]", {"gamma2_radps", "gamma2_threshold_radps"}, 1.0},
      {"Lambda ailerons [deg]",
       {"lambda_aileron1_rad", "lambda_aileron2_rad", "lambda_threshold_aileron1_rad"},
       180.0 / kPi},
      {"Lambda elevators [deg]",
       {"lambda_elevator1_rad", "lambda_elevator2_rad", "lambda_threshold_elevator1_rad"},
       180.0 / kPi},
      {"Lambda rudder [deg]", {"lambda_rudder_rad", "lambda_threshold_rudder_rad"}, 180.0 / kPi},
      {"LP1 residuals [rad/s]",
       {"lp1_residual_p_radps", "lp1_residual_q_radps", "lp1_residual_r_radps"},
       1.0},
      {"excitation [deg]", {"excitation_rad"}, 180.0 / kPi},
      // health: lock_in only (absent signals are skipped): phi^, its sigma, the threshold.
      {"lock-in missing fraction [-]",
       {"lockin_missing_fraction", "lockin_sigma", "lockin_failed_fraction"},
       1.0},
  };
  return k;
}

}  // namespace fdisim::config
