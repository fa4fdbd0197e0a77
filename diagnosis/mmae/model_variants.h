// SPDX-License-Identifier: MIT
#pragma once

#include <vector>

#include <Eigen/Dense>

#include "numerics/linear_model.h"

// The variants of a linear model a filter bank is built from: the hard failures of Rupp Sec.
// 3.4, actuator lags, and the normalised coordinates of Rupp App. A.9.
namespace fdisim::diagnosis {

/// Hard failure of actuator `input`: its column of B (and D) zeroed (Rupp Sec. 3.4).
numerics::LinearModel with_failed_actuator(const numerics::LinearModel& model, int input);
/// Hard failure of sensor `output`: its row of C (and D) zeroed (Rupp Sec. 3.4).
numerics::LinearModel with_failed_sensor(const numerics::LinearModel& model, int output);

/// The model with a first-order lag 1/(tau_j s + 1) on every input j with tau_s[j] > 0 (an
/// actuator), appended as states "lag:<input>" after the model's own (ours, not in Rupp: his
/// plant has no actuator dynamics): x_lag' = (u - x_lag) / tau, and the lagged input acts
/// through its old B and D columns on x_lag. A hard failure (with_failed_actuator) or a
/// lock-in-place parameter (Eq. 4.44) then acts on the lag's input: the surface moves to its
/// new position through the lag, as the plant's does. tau_s has one entry per input.
numerics::LinearModel with_input_lag(const numerics::LinearModel& model,
                                     const std::vector<double>& tau_s);

/// Diagonal scaling between physical and normalised coordinates (Rupp App. A.9):
/// x = T_x x_n, u = T_u u_n, y = T_y y_n, so each normalised signal is the physical one in
/// units of its typical magnitude. Empty vectors mean identity.
struct Normalization {
  Eigen::VectorXd x_scale;  ///< diagonal of T_x
  Eigen::VectorXd u_scale;  ///< diagonal of T_u
  Eigen::VectorXd y_scale;  ///< diagonal of T_y
};

/// The model in normalised coordinates: A_n = T_x^-1 A T_x, B_n = T_x^-1 B T_u,
/// C_n = T_y^-1 C T_x, D_n = T_y^-1 D T_u; operating point divided likewise.
numerics::LinearModel normalized(const numerics::LinearModel& model, const Normalization& scaling);

/// Fills empty scale vectors with ones and checks sizes and positivity against the model.
Normalization validated(const Normalization& scaling, const numerics::LinearModel& model);

}  // namespace fdisim::diagnosis
