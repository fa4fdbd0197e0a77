// SPDX-License-Identifier: MIT
#include "diagnosis/smac_fdi/smac_fdi_setup.h"
#include "numerics/units.h"

#include "diagnosis/smac_fdi/smac_fdi_config.h"

#include <stdexcept>
#include <string>

namespace fdisim::diagnosis::smac_fdi {
using fdisim::numerics::kPi;

int group_axis(const std::string& group) {
  if (group == "aileron") return 0;
  if (group == "elevator") return 1;
  if (group == "rudder") return 2;
  throw std::invalid_argument("SmacFdi: surface group '" + group +
                              "': expected aileron, elevator or rudder");
}

SmacFdi::Params smac_fdi_params(const model::AircraftParams& aircraft,
                                const ControllerTuning& tuning) {
  SmacFdi::Params p;
  p.dt_s = 0.02;  // Sec. 4: 50 Hz
  p.residual.model.aircraft = aircraft;
  p.residual.model.torque_factor = 0.75;  // Sec. 4: torques reduced by 25%
  p.health.f3_hz = tuning.f3_hz;
  p.residual.air_filter_hz = tuning.air_filter_hz;
  p.residual.beta_from_accel = tuning.beta_from_accel;
  p.detector.gamma2_threshold_radps = tuning.gamma2_threshold_radps;
  p.isolator.axis_threshold_radps = tuning.axis_threshold_radps;
  const int n = static_cast<int>(aircraft.surfaces.size());
  for (int i = 0; i < n; ++i) {
    const model::SurfaceParams& s = aircraft.surfaces[static_cast<std::size_t>(i)];
    const int axis = group_axis(s.group);
    const GroupTuning& g =
        axis == 0 ? tuning.aileron : (axis == 1 ? tuning.elevator : tuning.rudder);
    ActuatorHealthEvaluator::Channel c;
    c.lambda_steps = g.lambda_steps;
    c.weights = model::SurfaceVector::Zero(n);
    c.weights[i] = 1.0;
    c.weights *= g.signal_gain;
    c.f3_hz = g.f3_hz;
    c.detector = g.ahe_detector;
    p.health.channels.push_back(c);
    p.isolator.surfaces.push_back({axis, g.lambda_threshold_rad, g.test_s});
    if (g.excitation_frequency_hz > 0.0) {
      p.excitation.surface_omega_radps.resize(static_cast<std::size_t>(n), 0.0);
      p.excitation.surface_omega_radps[static_cast<std::size_t>(i)] =
          2.0 * kPi * g.excitation_frequency_hz;
    }
  }
  return p;
}

SmacFdi::Params smac_fdi_params(const model::AircraftParams& aircraft, const SmacFdiConfig& c,
                                double dt_s) {
  const SmacFdi::Params from_tuning = smac_fdi_params(aircraft, c.tuning);
  SmacFdi::Params p = from_tuning;
  p.dt_s = dt_s;
  p.residual.model.torque_factor = c.torque_factor;
  // The blocks' Params as configured, with what the tuning and the aircraft decide kept.
  p.detector = c.detector;
  p.detector.gamma2_threshold_radps = from_tuning.detector.gamma2_threshold_radps;
  p.excitation = c.excitation;
  p.excitation.surface_omega_radps = from_tuning.excitation.surface_omega_radps;
  p.isolator = c.isolator;
  p.isolator.axis_threshold_radps = from_tuning.isolator.axis_threshold_radps;
  p.isolator.surfaces = from_tuning.isolator.surfaces;
  p.use_lock_in = c.use_lock_in;
  p.lock_in = c.lock_in;
  // `health: lock_in` takes the isolator's health test over from the response test.
  p.use_response = c.use_response && !c.use_lock_in;
  p.response = c.response;
  p.response_attitude = c.response_attitude;
  return p;
}

const std::vector<fields::Preset<SmacFdiConfig>>& smac_fdi_presets() {
  static const std::vector<fields::Preset<SmacFdiConfig>> presets = [] {
    const SmacFdiConfig loop;
    // Ducard (2015) where it prints a value: Lambda_thresh 0.01 rad for every actuator
    // (Example 1), p~, q~, r~ thresholds 0.03, 0.2, 0.5 (Sec. 3.5), the measured sideslip and
    // no air-data prefilter (Sec. 3.1), Eq. (17) without a signal gain. Gamma2,thresh 0.025,
    // LP1/LP2 0.4 Hz, A 2 deg, 1 Hz and the torques x 0.75 are the paper's in both. What the
    // paper leaves to experiment (lambda, f_i3, the isolator's timing) keeps the loop's.
    SmacFdiConfig paper = loop;
    paper.tuning.beta_from_accel = false;
    paper.tuning.air_filter_hz = 0.0;
    paper.tuning.axis_threshold_radps = Eigen::Vector3d(0.03, 0.2, 0.5);
    for (GroupTuning* g : {&paper.tuning.aileron, &paper.tuning.elevator, &paper.tuning.rudder}) {
      g->lambda_threshold_rad = 0.01;
      g->signal_gain = 1.0;
    }
    // Issue 20: the whole envelope (24-36 m/s, calm to moderate turbulence, stuck 0.5-10 deg)
    // with one set of values, chosen on deploy/campaigns/tuning-smac-fdi.yaml (seed 290001)
    // and judged on envelope-smac-fdi.yaml (docs/schemes/smac-fdi.md, "The robust preset"):
    // the normalised detector (its threshold follows each axis's measured fault-free spread,
    // so turbulence raises it), the rate-response test comparing the partners of a group
    // (fault_isolator.h), judged on the measured attitude, and an excitation of 4 deg at
    // 30 m/s that keeps its moment at lower airspeeds (x (30/V)^2, at most x 1.5).
    SmacFdiConfig robust = loop;
    robust.tuning.air_filter_hz = 0.0;
    robust.detector.normalized = true;
    robust.detector.norm_threshold = 6.5;
    robust.detector.arm_s = 2.0;
    robust.detector.release_fraction = 0.8;
    robust.detector.norm_learn_hz = 0.001;
    robust.detector.norm_average_s = 10.0;
    robust.excitation.amplitude_rad = 4.0 * kPi / 180.0;
    robust.excitation.qbar_reference_mps = 30.0;
    robust.excitation.max_amplitude_scale = 1.5;
    robust.use_response = true;
    robust.response_attitude = true;
    return std::vector<fields::Preset<SmacFdiConfig>>{
        {"robust",
         "the default: holds across the envelope (issue 20): normalised detector, partners "
         "compared by their measured response, 4 deg excitation kept in moment to 24 m/s "
         "(docs/schemes/smac-fdi.md)",
         robust},
        {"loop",
         "the paper's values where this project's loop allows them, the rest measured "
         "with it (docs/schemes/smac-fdi.md, Deviations)",
         loop},
        {"paper", "the values Ducard (2015) prints (Sec. 3-4, Example 1); the rest the loop's",
         paper},
    };
  }();
  return presets;
}

}  // namespace fdisim::diagnosis::smac_fdi
