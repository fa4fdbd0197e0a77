// SPDX-License-Identifier: MIT
#include "numerics/gaussian.h"

#include <cmath>
#include <limits>

namespace fdisim::numerics {

double gaussian_log_density(const Eigen::VectorXd& r, const Eigen::LLT<Eigen::MatrixXd>& Q_llt) {
  if (Q_llt.info() != Eigen::Success) return -std::numeric_limits<double>::infinity();
  constexpr double kLog2Pi = 1.8378770664093454836;
  const Eigen::MatrixXd& L = Q_llt.matrixLLT();
  double log_det = 0.0;
  for (Eigen::Index i = 0; i < L.rows(); ++i) log_det += 2.0 * std::log(L(i, i));
  const Eigen::VectorXd w = Q_llt.matrixL().solve(r);  // r^T Q^-1 r = |L^-1 r|^2
  // Rupp Eq. 3.31 (log)
  return -0.5 * static_cast<double>(r.size()) * kLog2Pi - 0.5 * log_det - 0.5 * w.squaredNorm();
}

double gaussian_log_density(const Eigen::VectorXd& r, const Eigen::MatrixXd& Q) {
  return gaussian_log_density(r, Eigen::LLT<Eigen::MatrixXd>(Q));
}

}  // namespace fdisim::numerics
