// SPDX-License-Identifier: MIT
#pragma once

#include <Eigen/Core>

namespace fdisim::numerics {

/// A discrete-time linear model over one step of a fixed period,
///   x_{k+1} = Phi x_k + Gamma u_k + w_k,   y_k = C x_k + D u_k,   cov(w_k) = Qd.
/// Phi and Gamma are the Ad, Bd of control texts and Rupp's F, G (Eq. 3.36); C is his H.
/// What a discretisation does not produce stays empty: C and D when only the state equation
/// is wanted (zoh_discretize), Qd when no process noise was discretised.
struct DiscreteModel {
  Eigen::MatrixXd Phi;    ///< n x n
  Eigen::MatrixXd Gamma;  ///< n x m
  Eigen::MatrixXd C;      ///< p x n, or empty
  Eigen::MatrixXd D;      ///< p x m, or empty (= zero)
  Eigen::MatrixXd Qd;     ///< n x n, or empty

  int states() const { return static_cast<int>(Phi.rows()); }
  int inputs() const { return static_cast<int>(Gamma.cols()); }
  int outputs() const { return static_cast<int>(C.rows()); }
};

}  // namespace fdisim::numerics
