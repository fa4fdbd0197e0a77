// SPDX-License-Identifier: MIT
#include "control/mrac/state_space.h"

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

}  // namespace fdisim::control::mrac
