// SPDX-License-Identifier: MIT
#include "control/mrac/balanced_truncation.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace fdisim::control::mrac {

Eigen::MatrixXd solve_lyapunov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q) {
  const int n = static_cast<int>(A.rows());
  // vec(A X + X A^T) = (I (x) A + A (x) I) vec(X), column-major vec.
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n * n, n * n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      K.block(j * n, i * n, n, n) += A(j, i) * Eigen::MatrixXd::Identity(n, n);  // A (x) I
      if (i == j) K.block(i * n, i * n, n, n) += A;                              // I (x) A
    }
  }
  const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(Q.data(), n * n);
  const Eigen::VectorXd x = K.fullPivLu().solve(-q);
  Eigen::MatrixXd X = Eigen::Map<const Eigen::MatrixXd>(x.data(), n, n);
  return 0.5 * (X + X.transpose());
}

BalancedTruncation balanced_truncation(const StateSpace& ss, int order) {
  const int n = ss.order();
  if (order < 1 || order > n) {
    throw std::invalid_argument("balanced_truncation: order: expected 1.." + std::to_string(n) +
                                ", got " + std::to_string(order));
  }
  const Eigen::VectorXcd poles = ss.A.eigenvalues();
  for (int i = 0; i < n; ++i) {
    if (poles(i).real() >= 0.0) {
      throw std::invalid_argument("balanced_truncation: A: expected a stable (Hurwitz) matrix");
    }
  }
  const Eigen::MatrixXd Wc = solve_lyapunov(ss.A, ss.B * ss.B.transpose());
  const Eigen::MatrixXd Wo = solve_lyapunov(ss.A.transpose(), ss.C.transpose() * ss.C);
  const Eigen::LLT<Eigen::MatrixXd> llt_c(Wc);
  const Eigen::LLT<Eigen::MatrixXd> llt_o(Wo);
  if (llt_c.info() != Eigen::Success || llt_o.info() != Eigen::Success) {
    throw std::invalid_argument(
        "balanced_truncation: model: expected a minimal realisation (Gramian not positive "
        "definite)");
  }
  const Eigen::MatrixXd Lc = llt_c.matrixL();
  const Eigen::MatrixXd Lo = llt_o.matrixL();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(Lo.transpose() * Lc,
                                              Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::VectorXd sigma = svd.singularValues();
  const Eigen::VectorXd inv_sqrt = sigma.cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXd T = Lc * svd.matrixV() * inv_sqrt.asDiagonal();
  const Eigen::MatrixXd Tinv = inv_sqrt.asDiagonal() * svd.matrixU().transpose() * Lo.transpose();

  BalancedTruncation out;
  out.balanced.A = Tinv * ss.A * T;
  out.balanced.B = Tinv * ss.B;
  out.balanced.C = ss.C * T;
  out.balanced.D = ss.D;
  out.reduced.A = out.balanced.A.topLeftCorner(order, order);
  out.reduced.B = out.balanced.B.topRows(order);
  out.reduced.C = out.balanced.C.head(order);
  out.reduced.D = ss.D;
  out.hankel_singular_values = sigma;
  return out;
}

}  // namespace fdisim::control::mrac
