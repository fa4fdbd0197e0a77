// SPDX-License-Identifier: MIT
#include "diagnosis/sfdi/discretize.h"

#include <cmath>
#include <stdexcept>

namespace fdisim::diagnosis::sfdi {

Eigen::MatrixXd matrix_exponential(const Eigen::MatrixXd& M) {
  const auto n = M.rows();
  const double norm = M.cwiseAbs().rowwise().sum().maxCoeff();  // infinity norm
  int squarings = 0;
  if (norm > 0.5) squarings = static_cast<int>(std::ceil(std::log2(norm / 0.5)));
  const Eigen::MatrixXd S = M / std::ldexp(1.0, squarings);
  Eigen::MatrixXd term = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd sum = term;
  for (int k = 1; k <= 12; ++k) {
    term = term * S / static_cast<double>(k);
    sum += term;
  }
  for (int i = 0; i < squarings; ++i) sum = sum * sum;
  return sum;
}

DiscreteModel discretize(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                         const Eigen::MatrixXd& Qc, double dt_s) {
  const auto n = A.rows(), m = B.cols();
  if (A.cols() != n || B.rows() != n || Qc.rows() != n || Qc.cols() != n || !(dt_s > 0.0)) {
    throw std::invalid_argument("discretize: A n x n, B n x m, Qc n x n and dt_s > 0 expected");
  }
  DiscreteModel d;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + m, n + m);
  M.topLeftCorner(n, n) = A * dt_s;
  M.topRightCorner(n, m) = B * dt_s;
  const Eigen::MatrixXd E = matrix_exponential(M);
  d.Phi = E.topLeftCorner(n, n);
  d.Gamma = E.topRightCorner(n, m);

  // Van Loan: exp([[-A, Qc], [0, A']] dt) = [[., Phi^-1 Qd], [0, Phi']].
  Eigen::MatrixXd V = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  V.topLeftCorner(n, n) = -A * dt_s;
  V.topRightCorner(n, n) = Qc * dt_s;
  V.bottomRightCorner(n, n) = A.transpose() * dt_s;
  const Eigen::MatrixXd F = matrix_exponential(V);
  const Eigen::MatrixXd Phi_t = F.bottomRightCorner(n, n);
  d.Qd = Phi_t.transpose() * F.topRightCorner(n, n);
  d.Qd = 0.5 * (d.Qd + d.Qd.transpose());
  return d;
}

}  // namespace fdisim::diagnosis::sfdi
