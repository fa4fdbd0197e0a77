// SPDX-License-Identifier: MIT
// The MRAC design from the project's own aircraft (Rupp sec. 2.3 done on our model): the
// vertical dynamics linearised at the trim point (plant/linearize), the elevator group under
// equal actuation as one input, optionally reduced by balanced truncation (Eq. 2.68-2.69),
// then the matching parameters of Eq. 2.29.
#pragma once

#include <vector>

#include "control/mrac/balanced_truncation.h"
#include "control/mrac/matching.h"
#include "control/mrac/mrac.h"
#include "model/aircraft_model.h"
#include "model/linearize.h"
#include "model/trim.h"

namespace fdisim::control::mrac {

struct PitchDesignOptions {
  std::vector<int> group_surfaces;          ///< indices of the equally actuated surfaces
  std::vector<double> P_m_roots{-1.0};      ///< reference model poles (Eq. 2.70)
  std::vector<double> Lambda_roots{-10.0};  ///< ASG poles (Eq. 2.73)
  int reduce_order = 2;  ///< balanced truncation to this order; 0: the full four states
};

struct PitchDesign {
  /// The four-state model in Rupp's order x = [theta, q, u, w] (Eq. 2.60), y = theta, one
  /// column per group surface (Eq. 2.63 analogue).
  StateSpace four_state;
  StateSpace equal_actuation;  ///< the sum of the group's columns (Fig. 3)
  TransferFunction full_tf;    ///< of equal_actuation (Eq. 2.64 analogue, times the sum of c_ui)
  Eigen::VectorXd hankel_singular_values;  ///< Eq. 2.68 analogue
  TransferFunction design_tf;  ///< the plant the matching is solved for (reduced or full)
  MatchingProblem problem;
  MatchingParameters matching;
};

/// Linearises `model` at `trim` (states theta, q, u, w; the others held) and designs.
/// Throws std::invalid_argument for an empty group or a non-Hurwitz P_m / Lambda.
PitchDesign design_pitch_mrac(const model::AircraftModel& model, const model::TrimPoint& trim,
                              const PitchDesignOptions& options);

}  // namespace fdisim::control::mrac
