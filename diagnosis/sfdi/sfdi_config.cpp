// SPDX-License-Identifier: MIT
#include "diagnosis/sfdi/sfdi_config.h"

#include <cmath>

namespace fdisim::diagnosis::sfdi {

SfdiObserver::Params observer_params(const SfdiConfig& c, const model::AircraftParams& aircraft,
                                     const model::TrimRequest& trim, int decimation) {
  SfdiObserver::Params o;
  o.aircraft = aircraft;
  o.trim = trim;
  o.dt_s = kObserverDt_s;
  o.variant = c.variant;
  o.model_uncertainty = c.model_uncertainty;
  o.warmup_steps = static_cast<int>(std::lround(c.warmup_s / kObserverDt_s));
  o.attitude_aiding = c.attitude_aiding;
  o.heading_aiding = c.heading_aiding;
  o.latch = c.latch;
  o.baseline_tau_steps = c.baseline_tau_s / kObserverDt_s;
  o.baseline_start_steps = static_cast<int>(std::lround(c.baseline_start_s / kObserverDt_s));
  o.baseline_max_weighted = c.baseline_max;
  o.release_samples = static_cast<int>(std::lround(c.release_s / kObserverDt_s));
  o.gain = default_gain_design(kObserverDt_s, decimation, c.attitude_aiding, c.heading_aiding);
  o.design_turbulence.enabled = c.design_turbulence_w20_mps > 0.0;
  o.design_turbulence.wind_speed_20ft_mps = c.design_turbulence_w20_mps;
  return o;
}

const std::vector<fields::Preset<SfdiConfig>>& sfdi_presets() {
  static const std::vector<fields::Preset<SfdiConfig>> presets = [] {
    const SfdiConfig project;
    SfdiConfig robust = project;
    robust.latch = false;  // issue 21: the alarm releases, a second fault is isolated as itself
    robust.baseline_tau_s = 30.0;  // issue 21: the model error's offsets are not faults
    SfdiConfig paper = project;
    // The deviations from Eq. (5) off (sfdi_observer.h: without them a roll error and an r
    // bias drift in turbulence).
    paper.attitude_aiding = false;
    paper.heading_aiding = false;
    return std::vector<fields::Preset<SfdiConfig>>{
        {"robust", "project with an alarm that releases when the evidence goes (issue 21)", robust},
        {"project", "Eq. (5) with attitude and heading aiding (docs/schemes/sfdi-observer.md)",
         project},
        {"paper", "the outputs of Ariola et al. (2015) Eq. (5) only", paper},
    };
  }();
  return presets;
}

}  // namespace fdisim::diagnosis::sfdi
