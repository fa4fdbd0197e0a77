// SPDX-License-Identifier: MIT
#include "model/dryden_filter.h"

#include <algorithm>
#include <cmath>

namespace fdisim::model {

namespace {
constexpr double kSqrt3 = 1.7320508075688772;
}  // namespace

ExpMoments exp_moments(double x) {
  if (x < 1.0) {
    // Sum_k (-x)^k / (k! (n + k + 1)); stops once a term is below 1e-18 (J_n >= 1/(3e) here),
    // at most 21 terms at x < 1. Reciprocals from a table: divisions would dominate the step.
    static constexpr double kInv[23] = {1.0,      1.0 / 2,  1.0 / 3,  1.0 / 4,  1.0 / 5,  1.0 / 6,
                                        1.0 / 7,  1.0 / 8,  1.0 / 9,  1.0 / 10, 1.0 / 11, 1.0 / 12,
                                        1.0 / 13, 1.0 / 14, 1.0 / 15, 1.0 / 16, 1.0 / 17, 1.0 / 18,
                                        1.0 / 19, 1.0 / 20, 1.0 / 21, 1.0 / 22, 1.0 / 23};
    double j0 = 0.0, j1 = 0.0, j2 = 0.0;
    double term = 1.0;  // (-x)^k / k!
    for (int k = 0; k <= 20; ++k) {
      j0 += term * kInv[k];
      j1 += term * kInv[k + 1];
      j2 += term * kInv[k + 2];
      term *= -x * kInv[k];
      if (std::abs(term) < 1e-18) break;
    }
    return {j0, j1, j2};
  }
  // At x >= 1 the closed forms lose at most about one digit.
  const double e = std::exp(-x);
  return {(1.0 - e) / x, (1.0 - e * (1.0 + x)) / (x * x),
          (2.0 - e * (2.0 + 2.0 * x + x * x)) / (x * x * x)};
}

double DrydenFirstOrder::step(double dtheta, double n) {
  // Exact: x_{k+1} = e^{-d} x_k + sqrt(1 - e^{-2d}) n (Ornstein-Uhlenbeck, unit variance).
  x_ = std::exp(-dtheta) * x_ + std::sqrt(-std::expm1(-2.0 * dtheta)) * n;
  return x_;
}

void DrydenSecondOrder::reset(double n1, double n2) {
  // Cholesky factor of the stationary covariance [[1/2, 1/4], [1/4, 1/4]].
  x1_ = std::sqrt(0.5) * n1;
  x2_ = (std::sqrt(2.0) / 4.0) * n1 + (1.0 / (2.0 * std::sqrt(2.0))) * n2;
}

double DrydenSecondOrder::step(double dtheta, double n1, double n2) {
  if (!(dtheta > 0.0)) return output();  // frozen field: no distance flown, no change
  // A = [[-1, 0], [1, -1]], B = [1, 0]^T: e^{A s} = e^{-s} [[1, 0], [s, 1]], so
  // Q_d = int_0^d e^{-2s} [[1, s], [s, s^2]] ds, entries d^{n+1} J_n(2 d).
  const ExpMoments j = exp_moments(2.0 * dtheta);
  const double q11 = dtheta * j.j0;
  const double q12 = dtheta * dtheta * j.j1;
  const double q22 = dtheta * dtheta * dtheta * j.j2;
  const double l11 = std::sqrt(q11);
  const double l21 = q12 / l11;
  const double l22 = std::sqrt(std::max(0.0, q22 - l21 * l21));
  const double e = std::exp(-dtheta);
  const double x1 = e * x1_ + l11 * n1;
  const double x2 = e * (dtheta * x1_ + x2_) + l21 * n1 + l22 * n2;
  x1_ = x1;
  x2_ = x2;
  return output();
}

double DrydenSecondOrder::output() const { return kSqrt3 * x1_ + (1.0 - kSqrt3) * x2_; }

double LaggedDerivative::step(double y, double dtheta, double tau) {
  const double h = std::max(0.0, dtheta) / tau;
  // First-order hold: z_{k+1} = E z_k + (1 - E) y_k + (1 - (1 - E)/h) (y_{k+1} - y_k).
  const double e = std::exp(-h);
  const double one_minus_e = -std::expm1(-h);
  // 1 - (1 - E)/h by its series where the difference cancels.
  const double c = (h < 1e-4) ? h * (0.5 - h * (1.0 / 6.0 - h / 24.0)) : 1.0 - one_minus_e / h;
  z_ = e * z_ + one_minus_e * y_prev_ + c * (y - y_prev_);
  y_prev_ = y;
  return (y - z_) / tau;
}

}  // namespace fdisim::model
