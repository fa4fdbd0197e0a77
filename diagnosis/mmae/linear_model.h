// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

namespace fdisim::diagnosis {

/// A continuous-time linear model about an operating point, the source every filter bank is
/// built from (Rupp Eq. 3.32, with a feed-through D):
///   d(x - x_op)/dt = A (x - x_op) + B (u - u_op),   y - y_op = C (x - x_op) + D (u - u_op).
/// Any source of matrices (the thesis appendix, a numerical linearisation at trim) fills it.
/// Empty operating-point vectors mean zero.
struct LinearModel {
  Eigen::MatrixXd A;                      ///< n x n
  Eigen::MatrixXd B;                      ///< n x m
  Eigen::MatrixXd C;                      ///< p x n
  Eigen::MatrixXd D;                      ///< p x m (empty = zero)
  std::vector<std::string> state_names;   ///< n names, with units (e.g. "p_radps")
  std::vector<std::string> input_names;   ///< m names
  std::vector<std::string> output_names;  ///< p names
  Eigen::VectorXd x_op;                   ///< operating-point state (empty = 0)
  Eigen::VectorXd u_op;                   ///< operating-point input (empty = 0)
  Eigen::VectorXd y_op;                   ///< operating-point output (empty = 0)

  int states() const { return static_cast<int>(A.rows()); }
  int inputs() const { return static_cast<int>(B.cols()); }
  int outputs() const { return static_cast<int>(C.rows()); }
};

/// Throws std::invalid_argument naming `what` and the field if the dimensions or names do not
/// agree. Fills empty D / x_op / u_op / y_op with zeros in the returned copy.
LinearModel validated(const LinearModel& model, const std::string& what);

/// Hard failure of actuator `input`: its column of B (and D) zeroed (Rupp Sec. 3.4).
LinearModel with_failed_actuator(const LinearModel& model, int input);
/// Hard failure of sensor `output`: its row of C (and D) zeroed (Rupp Sec. 3.4).
LinearModel with_failed_sensor(const LinearModel& model, int output);

/// The model with a first-order lag 1/(tau_j s + 1) on every input j with tau_s[j] > 0 (an
/// actuator), appended as states "lag:<input>" after the model's own (ours, not in Rupp: his
/// plant has no actuator dynamics): x_lag' = (u - x_lag) / tau, and the lagged input acts
/// through its old B and D columns on x_lag. A hard failure (with_failed_actuator) or a
/// lock-in-place parameter (Eq. 4.44) then acts on the lag's input: the surface moves to its
/// new position through the lag, as the plant's does. tau_s has one entry per input.
LinearModel with_input_lag(const LinearModel& model, const std::vector<double>& tau_s);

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
LinearModel normalized(const LinearModel& model, const Normalization& scaling);

/// Fills empty scale vectors with ones and checks sizes and positivity against the model.
Normalization validated(const Normalization& scaling, const LinearModel& model);

/// Discrete model x(t+1) = F x(t) + G u(t), y(t) = H x(t) + D u(t).
struct DiscreteModel {
  Eigen::MatrixXd F, G, H, D;
};

/// Euler forward discretisation, Rupp Eq. 3.36-3.37: F = t_s A + I, G = t_s B, H = C.
DiscreteModel euler_discretize(const LinearModel& model, double ts_s);

}  // namespace fdisim::diagnosis
