// SPDX-License-Identifier: MIT
#pragma once

// What a scenario sets of the SFDI observer (kind `sfdi`, its `params:` map), declared once
// (fields/field.h); the rest of SfdiObserver::Params comes from the aircraft and the trim.

#include <string>
#include <vector>

#include "diagnosis/sfdi/sfdi_observer.h"
#include "fields/field.h"

namespace fdisim::diagnosis::sfdi {

inline fields::EnumNames<ObserverVariant> enum_names(ObserverVariant) {
  static constexpr fields::EnumName<ObserverVariant> kNames[] = {{ObserverVariant::kfi, "kfi"},
                                                                 {ObserverVariant::kf, "kf"}};
  return fields::names_of(kNames);
}

struct SfdiConfig {
  ObserverVariant variant = ObserverVariant::kfi;
  /// The weights file L (weights_file.h), relative to the scenario's folder; "": L = 1 (tuning).
  std::string weights;
  double model_uncertainty = 0.05;  ///< SfdiObserver::Params::model_uncertainty [-]
  double warmup_s = 10.0;           ///< SfdiObserver::Params::warmup_steps x 0.1 s [s]
  /// The gain's design turbulence W20 [m/s]; 0: none. Light MIL-F-8785C (7.7 m/s) by default.
  double design_turbulence_w20_mps = SfdiObserver::light_turbulence().wind_speed_20ft_mps;
  bool attitude_aiding = true;  ///< SfdiObserver::Params::attitude_aiding
  bool heading_aiding = true;   ///< SfdiObserver::Params::heading_aiding
  bool latch = true;            ///< DecisionLogic::Params::latch
  /// DecisionLogic::Params::release_samples x 0.1 s [s]: quiet time that ends an alarm.
  double release_s = 0.5;
  /// ResidualBaseline (SfdiObserver::Params::baseline_tau_steps x 0.1 s) [s]; 0: off.
  double baseline_tau_s = 0.0;
  double baseline_start_s = 2.0;  ///< SfdiObserver::Params::baseline_start_steps x 0.1 s [s]
  double baseline_max = 0.8;      ///< SfdiObserver::Params::baseline_max_weighted [-]
};

/// The observer step of SFDI Sec. 5.1 [s].
inline constexpr double kObserverDt_s = 0.1;

/// The observer's Params for `config` (weights left empty: the caller reads the file), with
/// `decimation` base steps per observer step.
SfdiObserver::Params observer_params(const SfdiConfig& config,
                                     const model::AircraftParams& aircraft,
                                     const model::TrimRequest& trim, int decimation);

/// `robust` (the default, issue 21): `project` with an alarm that releases when the evidence
/// goes (no latch); `project`: Eq. (5) with attitude and heading aiding, the design for light
/// turbulence and 5 % model uncertainty, the alarm latched; `paper`: `project` with the
/// outputs of Eq. (5) only.
const std::vector<fields::Preset<SfdiConfig>>& sfdi_presets();

template <class V>
void visit_fields(V& v, SfdiConfig& c) {
  v.field({"variant", "", "kfi: integrator-augmented (Sec. 3); kf: the plain Kalman filter"},
          c.variant);
  v.field({"weights", "", "file of the weights L, relative to the scenario's folder; \"\": L = 1"},
          c.weights);
  v.field(
      {"model_uncertainty", "", "relative error on the observer model's derivatives (its own copy)",
       fields::in_range(-0.5, 0.5)},
      c.model_uncertainty);
  v.field({"warmup_s", "s", "decision logic armed after this long (start-up transient)",
           fields::non_negative()},
          c.warmup_s);
  v.field({"design_turbulence_w20_mps", "m/s",
           "W20 of the turbulence the gain is designed for; 0: none", fields::in_range(0, 100)},
          c.design_turbulence_w20_mps);
  v.field({"attitude_aiding", "", "roll and pitch as extra outputs (no integrators)"},
          c.attitude_aiding);
  v.field({"heading_aiding", "", "the yaw too, psi a state; needs attitude_aiding"},
          c.heading_aiding);
  v.field({"latch", "", "the first alarm and its isolation hold for ever (the paper's rule)"},
          c.latch);
  v.field({"release_s", "s",
           "without latch: time with every weighted residual at or below 1 that ends an alarm",
           fields::in_range(0.1, 60)},
          c.release_s);
  v.field({"baseline_tau_s", "s",
           "time constant of the residuals' fault-free offset the decision removes; 0: off",
           fields::in_range(0, 3600)},
          c.baseline_tau_s);
  v.field({"baseline_start_s", "s", "the offset is learnt from this time of the flight on",
           fields::in_range(0, 60)},
          c.baseline_start_s);
  v.field({"baseline_max", "", "the largest offset removed, as a weighted residual",
           fields::in_range(0.01, 0.99)},
          c.baseline_max);
}

}  // namespace fdisim::diagnosis::sfdi
