// SPDX-License-Identifier: MIT
// Balanced truncation of a stable SISO model (Rupp sec. 2.3, Eq. 2.68-2.69, after [GEE-99]).
#pragma once

#include <Eigen/Dense>

#include "control/mrac/state_space.h"

namespace fdisim::control::mrac {

struct BalancedTruncation {
  StateSpace balanced;  ///< full-order balanced realisation
  StateSpace reduced;   ///< its first `order` states
  Eigen::VectorXd
      hankel_singular_values;  ///< diagonal of Wc = Wo of the balanced model, descending
};

/// Solves A X + X A^T + Q = 0 by the Kronecker form (fine for the orders used here).
Eigen::MatrixXd solve_lyapunov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q);

/// Square-root balanced truncation: Wc = Lc Lc^T, Wo = Lo Lo^T, Lo^T Lc = U S V^T,
/// T = Lc V S^-1/2. Throws std::invalid_argument if A is not Hurwitz or the model is not
/// minimal (a Gramian is not positive definite), or order is out of [1, n].
BalancedTruncation balanced_truncation(const StateSpace& ss, int order);

}  // namespace fdisim::control::mrac
