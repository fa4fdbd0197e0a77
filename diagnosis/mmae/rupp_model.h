// SPDX-License-Identifier: MIT
#pragma once

#include "diagnosis/mmae/model_variants.h"

namespace fdisim::diagnosis {

/// Rupp App. A.7: the tenth-order linearisation of Sec. 3.5 (states p, q, r, q0..q3, u, v, w;
/// inputs aileron 1, aileron 2, elevator, rudder 1, rudder 2, thrust; outputs p1, p2, q, r1,
/// r2, u, v, w), rebuilt from the damaged text extraction (see docs/schemes/mmae.md, What the
/// extraction lost).
numerics::LinearModel rupp_a7_model();

/// Rupp App. A.8: A.7 with q0 and q3 dropped (they do not influence the input/output
/// behaviour): states p, q, r, q1, q2, u, v, w. The model the thesis's filters use.
numerics::LinearModel rupp_a8_model();

/// Rupp App. A.9: the normalisation matrices T_x, T_u, T_y for the A.8 model (x = T_x x_n).
Normalization rupp_a9_normalization();

/// Indices into the A.8 model's inputs and outputs.
namespace rupp {
inline constexpr int kAileron1 = 0, kAileron2 = 1, kElevator = 2, kRudder1 = 3, kRudder2 = 4,
                     kThrust = 5;
inline constexpr int kRollRate1 = 0, kRollRate2 = 1, kPitchRate = 2, kYawRate1 = 3, kYawRate2 = 4,
                     kSpeedU = 5, kSpeedV = 6, kSpeedW = 7;
}  // namespace rupp

}  // namespace fdisim::diagnosis
