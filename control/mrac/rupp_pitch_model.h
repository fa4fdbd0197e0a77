// SPDX-License-Identifier: MIT
// The thesis's linear pitch model with three redundant elevators (Rupp Eq. 2.60-2.63), the
// plant of the MRAC design examples and of the linear Fig. 7 experiment.
#pragma once

#include <Eigen/Dense>

#include "control/mrac/state_space.h"

namespace fdisim::control::mrac {

/// x = [pitch attitude rad, pitch rate rad/s, u m/s, w m/s] (deviations from Eq. 2.60),
/// u = the three elevators' deflections in rad (deviations from Eq. 2.62), y = pitch attitude.
struct RuppPitchModel {
  Eigen::Matrix4d A;
  Eigen::Matrix<double, 4, 3> B;  ///< columns already scaled by the efficiencies c_ui (Eq. 2.61)
  Eigen::RowVector4d C;
  Eigen::Vector3d efficiencies;  ///< c_u1, c_u2, c_u3 = 1, 0.9, 1.1
};

/// Rupp Eq. 2.63 as printed.
RuppPitchModel rupp_pitch_model();

/// Eq. 2.63 as a three-input model (for the Gramians of Eq. 2.68).
StateSpace rupp_three_elevator_plant();

/// The single-input plant seen by the MRAC when all elevators get the same command
/// (equal actuation, Fig. 3): B * [1 1 1]^T.
StateSpace rupp_equal_actuation_plant();

}  // namespace fdisim::control::mrac
