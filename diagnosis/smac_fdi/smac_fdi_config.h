// SPDX-License-Identifier: MIT
#pragma once

// What a scenario sets of SMAC-FDI (kind `smac_fdi`, its `params:` map): the keys, their units,
// ranges and defaults, declared once here (fields/field.h), and the named presets. Everything
// else of SmacFdi::Params comes from the aircraft and the diagnoser's step (smac_fdi_params).

#include <vector>

#include "diagnosis/smac_fdi/smac_fdi.h"
#include "diagnosis/smac_fdi/smac_fdi_setup.h"
#include "fields/field.h"

namespace fdisim::diagnosis::smac_fdi {

/// The scheme's settings: the blocks' Params as a scenario sets them; what the aircraft and the
/// diagnoser's step decide (dt_s, the surfaces, the values ControllerTuning supplies) is
/// overwritten by smac_fdi_params(). A new option of a block is a member of its Params and one
/// line of its table (in its header): the kind's reader, `fdisim describe` and the docs follow.
struct SmacFdiConfig {
  double torque_factor = TurnRateModel::Params{}.torque_factor;  ///< Sec. 4: 0.75
  ControllerTuning tuning;
  FaultDetector::Params detector;
  ExcitationGenerator::Params excitation;
  FaultIsolator::Params isolator;
  bool use_lock_in = false;
  LockInHealthEvaluator::Params lock_in;
  bool use_response = false;
  ResponseTest::Params response;
  bool response_attitude = false;
};

/// The options tried and not adopted (docs/schemes/smac-fdi.md, "Experimental options"):
/// one group of the kind's table (`experimental:`) over members kept in the blocks they act in.
struct SmacFdiExperimental {
  FaultDetector::Params::Experimental& detector;
  FaultIsolator::Params::Experimental& isolator;
};

template <class V>
void visit_fields(V& v, SmacFdiExperimental& e) {
  visit_fields(v, e.detector);
  visit_fields(v, e.isolator);
}

/// The scheme's Params for this aircraft at a diagnoser step of dt_s.
SmacFdi::Params smac_fdi_params(const model::AircraftParams& aircraft, const SmacFdiConfig& config,
                                double dt_s);

/// `robust` (the default, issue 20): one set of values for the whole envelope; `loop`: the
/// paper's values where this project's loop allows them, the rest measured with it (README,
/// "Deviations from the paper"); `paper`: the values Ducard (2015) prints, where it prints one.
const std::vector<fields::Preset<SmacFdiConfig>>& smac_fdi_presets();

/// The kind's keys: each block's table (its header), in the order of Fig. 3.
template <class V>
void visit_fields(V& v, SmacFdiConfig& c) {
  v.field({"torque_factor", "", "model torques x this (Sec. 4: 0.75, a 25 % underestimate)",
           fields::positive()},
          c.torque_factor);
  visit_fields(v, c.tuning);
  visit_fields(v, c.detector);
  visit_fields(v, c.excitation);
  visit_fields(v, c.isolator);
  v.field(fields::Field{"health", "",
                        "health evaluation: the AHE's Lambda (the paper) or the "
                        "lock-in"}
              .named("lambda", "lock_in"),
          c.use_lock_in);
  visit_fields(v, c.lock_in);
  v.field({"response_test", "",
           "compared groups judged by the response test (response_test.h), not Lambda; off "
           "with health: lock_in"},
          c.use_response);
  visit_fields(v, c.response);
  v.field(fields::Field{"response_signal", "",
                        "what the response test demodulates: the axis's rate or attitude angle"}
              .named("rate", "attitude"),
          c.response_attitude);
  SmacFdiExperimental experimental{c.detector.experimental, c.isolator.experimental};
  v.group(fields::experimental_group("options tried and not adopted; see docs/schemes/smac-fdi.md"),
          experimental);
}

}  // namespace fdisim::diagnosis::smac_fdi
