// SPDX-License-Identifier: MIT
#pragma once

#include <Eigen/Core>

namespace fdisim::numerics {

/// Result of a discrete algebraic Riccati solve.
struct DareSolution {
  Eigen::MatrixXd X;       ///< the stabilising solution
  int iterations = 0;      ///< doubling steps taken
  double residual = 0.0;   ///< max |DARE(X)| entry, see dare_residual()
  bool converged = false;  ///< relative change below the tolerance within the iteration cap
};

/// Solves X = A'XA - A'XB (R + B'XB)^-1 B'XA + Q (control form; the filter Riccati equation is
/// this with A -> Phi', B -> C') by the structured doubling algorithm (Chu, Fan, Lin, Wang,
/// "Structure-preserving algorithms for periodic discrete-time algebraic Riccati equations",
/// 2004): A_0 = A, G_0 = B R^-1 B', H_0 = Q, W = I + G_k H_k,
/// A_{k+1} = A_k W^-1 A_k, G_{k+1} = G_k + A_k W^-1 G_k A_k', H_{k+1} = H_k + A_k' H_k W^-1 A_k,
/// H_k -> X quadratically when (A, B) is stabilisable and (A, Q^1/2) detectable.
/// Throws std::invalid_argument on inconsistent sizes or a singular R.
DareSolution solve_dare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                        const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R, int max_iterations = 60,
                        double tolerance = 1e-13);

/// Largest entry of |A'XA - X - A'XB (R + B'XB)^-1 B'XA + Q|.
double dare_residual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                     const Eigen::MatrixXd& R, const Eigen::MatrixXd& X);

}  // namespace fdisim::numerics
