// SPDX-License-Identifier: MIT
#pragma once

#include <Eigen/Core>

namespace fdisim::diagnosis::sfdi {

/// x_{k+1} = Phi x_k + Gamma u_k + w_k, cov(w_k) = Qd: the zero-order-hold equivalent of
/// dx/dt = A x + B u + noise of spectral density Qc over one step dt.
struct DiscreteModel {
  Eigen::MatrixXd Phi, Gamma, Qd;
};

/// Phi = e^{A dt}, Gamma = int_0^dt e^{A s} ds B (one exponential of [[A, B], [0, 0]] dt);
/// Qd = int_0^dt e^{A s} Qc e^{A' s} ds by Van Loan's method (IEEE TAC 23(3), 1978).
DiscreteModel discretize(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                         const Eigen::MatrixXd& Qc, double dt_s);

/// Matrix exponential by scaling and squaring of a degree-12 Taylor polynomial (the norm is
/// scaled below 1/2 first, so the truncation error is below 1e-17 relative).
Eigen::MatrixXd matrix_exponential(const Eigen::MatrixXd& M);

}  // namespace fdisim::diagnosis::sfdi
