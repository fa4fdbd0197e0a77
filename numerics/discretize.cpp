// SPDX-License-Identifier: MIT
#include "numerics/discretize.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include <unsupported/Eigen/MatrixFunctions>

namespace fdisim::numerics {
namespace {

void check_state_equation(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double dt_s) {
  std::ostringstream msg;
  if (A.rows() == 0 || A.cols() != A.rows()) {
    msg << "A: expected a non-empty square matrix, found " << A.rows() << "x" << A.cols();
  } else if (B.rows() != A.rows()) {
    msg << "B: expected " << A.rows() << " rows, found " << B.rows();
  } else if (!(dt_s > 0.0) || !std::isfinite(dt_s)) {
    msg << "dt_s: expected > 0, found " << dt_s;
  }
  if (!msg.str().empty()) throw std::invalid_argument("zoh_discretize: " + msg.str());
}

}  // namespace

Eigen::MatrixXd matrix_exponential(const Eigen::MatrixXd& M) { return M.exp(); }

DiscreteModel zoh_discretize(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double dt_s) {
  check_state_equation(A, B, dt_s);
  const auto n = A.rows(), m = B.cols();
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + m, n + m);
  M.topLeftCorner(n, n) = A * dt_s;
  M.topRightCorner(n, m) = B * dt_s;
  const Eigen::MatrixXd E = matrix_exponential(M);
  DiscreteModel d;
  d.Phi = E.topLeftCorner(n, n);
  d.Gamma = E.topRightCorner(n, m);
  return d;
}

DiscreteModel zoh_discretize(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                             const Eigen::MatrixXd& Qc, double dt_s) {
  DiscreteModel d = zoh_discretize(A, B, dt_s);
  d.Qd = van_loan_process_noise(A, Qc, dt_s);
  return d;
}

Eigen::MatrixXd van_loan_process_noise(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Qc,
                                       double dt_s) {
  const auto n = A.rows();
  if (n == 0 || A.cols() != n || Qc.rows() != n || Qc.cols() != n || !(dt_s > 0.0)) {
    throw std::invalid_argument("van_loan_process_noise: A n x n, Qc n x n and dt_s > 0 expected");
  }
  Eigen::MatrixXd V = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  V.topLeftCorner(n, n) = -A * dt_s;
  V.topRightCorner(n, n) = Qc * dt_s;
  V.bottomRightCorner(n, n) = A.transpose() * dt_s;
  const Eigen::MatrixXd F = matrix_exponential(V);
  const Eigen::MatrixXd Phi_t = F.bottomRightCorner(n, n);  // e^{A' dt}
  const Eigen::MatrixXd Qd = Phi_t.transpose() * F.topRightCorner(n, n);
  return 0.5 * (Qd + Qd.transpose());  // into a new matrix: in place it would alias
}

DiscreteModel euler_discretize(const LinearModel& model, double ts_s) {
  if (!(ts_s > 0.0)) {
    std::ostringstream msg;
    msg << "euler_discretize: ts_s: expected > 0, found " << ts_s;
    throw std::invalid_argument(msg.str());
  }
  const LinearModel m = validated(model, "euler_discretize");
  DiscreteModel d;
  // Rupp Eq. 3.37
  d.Phi = ts_s * m.A + Eigen::MatrixXd::Identity(m.states(), m.states());
  d.Gamma = ts_s * m.B;
  d.C = m.C;
  d.D = m.D;
  return d;
}

}  // namespace fdisim::numerics
