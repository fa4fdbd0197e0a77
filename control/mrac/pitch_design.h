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

/// The projection box of the robust law (derived here, tested in test_mrac_design): the set
/// the matching parameters theta*(c) move in when the group's gain drops to a share c of its
/// healthy value, c in [c_min, 1], c_min = the weakest surface's share of the group (its q-row
/// B entry over their sum: all but one failed), widened by `margin` times |theta*| of the
/// healthy group:
///  - theta1: Lambda(s) - theta1^T a(s) = Z_p(s) (monic) does not depend on the gain: the box
///    is theta1* +- margin |z_i|, z_i the coefficients of Z_p (for n = 2 the controller's own
///    pole -(lambda0 - theta1) then stays in (-(1 + margin) z0, -(1 - margin) z0), stable);
///  - theta2, theta0, k scale with 1/c (Eq. 2.29: k* = k_m / k_p): between theta* and
///    theta*/c_min;
///  - theta4 (0 healthy): what the free surfaces must add for the locked ones, at most
///    (1 - c_min) / c_min times the group's travel from trim `travel_rad`.
/// Throws std::invalid_argument for margin outside [0, 1) or a design with no surfaces.
struct ProjectionBox {
  Eigen::VectorXd theta_min, theta_max;
  double c_min = 1.0;
};
ProjectionBox projection_box(const PitchDesign& design, double margin, double travel_rad);

/// Linearises `model` at `trim` (states theta, q, u, w; the others held) and designs.
/// Throws std::invalid_argument for an empty group or a non-Hurwitz P_m / Lambda.
PitchDesign design_pitch_mrac(const model::AircraftModel& model, const model::TrimPoint& trim,
                              const PitchDesignOptions& options);

}  // namespace fdisim::control::mrac
