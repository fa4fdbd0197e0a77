// SPDX-License-Identifier: MIT
#pragma once

// What a scenario sets of the MMAE and EMMAE banks (kinds `mmae`, `emmae`), declared once
// (fields/field.h): the noise, probability and declaration parameters of Rupp ch. 3-4. The
// model, its inputs and outputs come from the scenario (components/config/diagnosers/).

#include "diagnosis/mmae/declaration.h"
#include "diagnosis/mmae/emmae.h"
#include "diagnosis/mmae/mmae.h"
#include "fields/field.h"

namespace fdisim::diagnosis {

/// Q_p of the failure EKFs (Rupp Eq. 4.60-4.61): one value for every monitored actuator, one
/// for every monitored sensor.
struct EmmaeQp {
  double actuators = Emmae::Monitored{}.Qp;
  double sensors = Emmae::Monitored{}.Qp;
};

template <class V>
void visit_fields(V& v, DeclarationParams& d) {
  v.field({"detect_threshold", "",
           "a failure is detected when the total failure probability "
           "passes it",
           fields::open_range(0.0, 1.0)},
          d.detect_threshold);
  v.field({"isolate_threshold", "", "one hypothesis above it is isolated",
           fields::Range{0.5, 1.0, false, true}},
          d.isolate_threshold);
  v.field({"dwell_steps", "diagnoser steps", "consecutive steps before a declaration",
           fields::at_least(1)},
          d.dwell_steps);
  v.field(
      {"hold", "", "hold a declared failure until another is declared or it is released (ours)"},
      d.hold);
  v.field({"release_dwell_steps", "diagnoser steps",
           "with hold: steps of confirmed no failure that release a verdict", fields::at_least(1)},
          d.release_dwell_steps);
}

/// The keys MMAE and EMMAE share (Rupp Eqs. 3.38-3.39, 4.61), on either bank's Params.
template <class V, class BankParams>
void visit_shared_fields(V& v, BankParams& p) {
  v.field({"rv", "", "R_v = rv I, process noise (normalised)", fields::positive()}, p.rv);
  v.field({"rr", "", "R_r = rr I, measurement noise (normalised)", fields::positive()}, p.rr);
  v.field({"p_floor", "", "lower limit of every probability (Sec. 3.5)", fields::in_range(0, 0.1)},
          p.p_floor);
  v.field({"p_initial_failure", "", "initial probability of each failure (Eq. 3.39)",
           fields::Range{0.0, 0.1, true, false}},
          p.p_initial_failure);
  v.field({"evidence_margin_per_s", "1/s",
           "nats per second every failure hypothesis must explain better than no failure (ours)",
           fields::non_negative()},
          p.evidence_margin_per_s);
  visit_fields(v, p.declaration);
}

template <class V>
void visit_fields(V& v, Mmae::Params& p) {
  v.field({"sigma0", "", "Sigma_0 = sigma0 I (Eq. 3.38, normalised)", fields::positive()},
          p.sigma0);
  visit_shared_fields(v, p);
  v.field({"dual_failures", "", "the hierarchical bank of Sec. 3.6"}, p.dual_failures);
}

template <class V>
void visit_fields(V& v, Emmae::Params& p) {
  v.field({"sigma10", "", "Sigma_10 = sigma10 I (Eq. 4.61, normalised)", fields::positive()},
          p.sigma10);
  v.field({"sigma30", "", "Sigma_30 (Eq. 4.61, normalised)", fields::positive()}, p.sigma30);
  visit_shared_fields(v, p);
  v.field({"jump_window_steps", "diagnoser steps",
           "the jump rule (ours): NIS window; 0: off, Rupp's EKF", fields::at_least(0)},
          p.jump_window_steps);
  v.field({"jump_tail", "", "the jump rule's chi-square upper tail", fields::open_range(0, 1)},
          p.jump_tail);
  v.field({"jump_qp", "", "Q_p added for one step on a jump", fields::positive()}, p.jump_qp);
}

template <class V>
void visit_fields(V& v, EmmaeQp& q) {
  v.field(
      {"qp_actuators", "", "Q_p of each actuator's failure EKF (Eq. 4.60)", fields::non_negative()},
      q.actuators);
  v.field({"qp_sensors", "", "Q_p of each sensor's failure EKF (Eq. 4.60)", fields::non_negative()},
          q.sensors);
}

}  // namespace fdisim::diagnosis
