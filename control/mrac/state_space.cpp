// SPDX-License-Identifier: MIT
#include "control/mrac/state_space.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace fdisim::control::mrac {

Polynomial characteristic_polynomial(const Eigen::MatrixXd& A) {
  const int n = static_cast<int>(A.rows());
  // Faddeev-LeVerrier: M_0 = 0, c_n = 1; M_k = A M_{k-1} + c_{n-k+1} I, c_{n-k} = -tr(A M_k)/k.
  std::vector<double> c(static_cast<std::size_t>(n) + 1, 0.0);
  c[static_cast<std::size_t>(n)] = 1.0;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n);
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  for (int k = 1; k <= n; ++k) {
    M = A * M + c[static_cast<std::size_t>(n - k + 1)] * I;
    c[static_cast<std::size_t>(n - k)] = -(A * M).trace() / k;
  }
  return Polynomial::ascending(c);
}

TransferFunction to_transfer_function(const StateSpace& ss, int input, double rel_tol) {
  if (input < 0 || input >= ss.inputs()) {
    throw std::invalid_argument("to_transfer_function: input: expected 0.." +
                                std::to_string(ss.inputs() - 1) + ", got " + std::to_string(input));
  }
  const Polynomial den = characteristic_polynomial(ss.A);
  const Polynomial closed = characteristic_polynomial(ss.A - ss.B.col(input) * ss.C);
  Polynomial num = (closed - den).trimmed(rel_tol);
  if (ss.D != 0.0 && ss.inputs() == 1) num = num + den * ss.D;
  return {num, den};
}

StateSpace controllable_canonical(const TransferFunction& tf) {
  const int n = tf.den.degree();
  if (n < 1) throw std::invalid_argument("controllable_canonical: den: expected degree >= 1");
  const Polynomial den = tf.den.monic();
  const double scale = 1.0 / tf.den.leading();
  StateSpace ss;
  ss.A = Eigen::MatrixXd::Zero(n, n);
  ss.A.topRightCorner(n - 1, n - 1) = Eigen::MatrixXd::Identity(n - 1, n - 1);
  for (int i = 0; i < n; ++i) ss.A(n - 1, i) = -den.coeff(i);
  ss.B = Eigen::MatrixXd::Zero(n, 1);
  ss.B(n - 1, 0) = 1.0;
  ss.D = tf.num.coeff(n) * scale;
  ss.C = Eigen::RowVectorXd::Zero(n);
  // num/den = D + (num - D den)/den; the strictly proper rest reads off the state x_i = s^i/den.
  for (int i = 0; i < n; ++i) ss.C(i) = tf.num.coeff(i) * scale - ss.D * den.coeff(i);
  return ss;
}

Eigen::MatrixXd matrix_exponential(const Eigen::MatrixXd& M) {
  // Scaling and squaring (Higham 2005 style, fixed degree 8 for simplicity): scale so that
  // ||M/2^s||_1 <= 0.5, where the [8/8] Pade error is far below double precision.
  const double norm = M.cwiseAbs().colwise().sum().maxCoeff();
  int s = 0;
  if (norm > 0.5) s = static_cast<int>(std::ceil(std::log2(norm / 0.5)));
  const Eigen::MatrixXd X = M / std::ldexp(1.0, s);
  const int q = 8;
  const int n = static_cast<int>(M.rows());
  Eigen::MatrixXd N = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd D = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd Xk = Eigen::MatrixXd::Identity(n, n);
  double c = 1.0;
  for (int k = 1; k <= q; ++k) {
    c = c * (q - k + 1) / (k * (2.0 * q - k + 1));
    Xk = Xk * X;
    N += c * Xk;
    D += ((k % 2 == 0) ? c : -c) * Xk;
  }
  Eigen::MatrixXd E = D.partialPivLu().solve(N);
  for (int i = 0; i < s; ++i) E = E * E;
  return E;
}

DiscreteModel zoh_discretise(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double dt_s) {
  const int n = static_cast<int>(A.rows());
  const int m = static_cast<int>(B.cols());
  Eigen::MatrixXd aug = Eigen::MatrixXd::Zero(n + m, n + m);
  aug.topLeftCorner(n, n) = A * dt_s;
  aug.topRightCorner(n, m) = B * dt_s;
  const Eigen::MatrixXd E = matrix_exponential(aug);
  return {E.topLeftCorner(n, n), E.topRightCorner(n, m)};
}

}  // namespace fdisim::control::mrac
