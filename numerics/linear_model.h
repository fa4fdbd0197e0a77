// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace fdisim::numerics {

/// A continuous-time linear model about an operating point,
///   d(x - x_op)/dt = A (x - x_op) + B (u - u_op),   y - y_op = C (x - x_op) + D (u - u_op),
/// with the names of its coordinates so that any consumer can check what it got. Every design
/// model of the project is one: a linearisation of the aircraft at trim (model::linearize,
/// SFDI Eq. 7), a thesis appendix's matrices (Rupp Eq. 3.32), the MRAC's pitch model.
/// Empty D and operating-point vectors mean zero (validated() fills them).
struct LinearModel {
  Eigen::MatrixXd A;                      ///< n x n
  Eigen::MatrixXd B;                      ///< n x m
  Eigen::MatrixXd C;                      ///< p x n
  Eigen::MatrixXd D;                      ///< p x m (empty = zero)
  std::vector<std::string> state_names;   ///< n names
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
/// agree or an entry is not finite. Fills empty D / x_op / u_op / y_op with zeros in the
/// returned copy.
LinearModel validated(const LinearModel& model, const std::string& what);

}  // namespace fdisim::numerics
