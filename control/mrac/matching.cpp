// SPDX-License-Identifier: MIT
#include "control/mrac/matching.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace fdisim::control::mrac {

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("solve_matching: " + what);
}

bool is_monic(const Polynomial& p) { return std::abs(p.leading() - 1.0) <= 1e-12; }

}  // namespace

Eigen::VectorXd MatchingParameters::theta() const {
  const Eigen::Index m = theta1.size();
  Eigen::VectorXd t(2 * m + 3);
  t << theta1, theta2, theta0, k, theta4;
  return t;
}

bool is_hurwitz(const Polynomial& p) {
  const int n = p.degree();
  if (n < 1) return true;
  Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(n, n);
  if (n > 1) companion.topRightCorner(n - 1, n - 1) = Eigen::MatrixXd::Identity(n - 1, n - 1);
  for (int i = 0; i < n; ++i) companion(n - 1, i) = -p.coeff(i) / p.leading();
  const Eigen::VectorXcd roots = companion.eigenvalues();
  return std::all_of(roots.data(), roots.data() + n,
                     [](const std::complex<double>& r) { return r.real() < 0.0; });
}

MatchingParameters solve_matching(const MatchingProblem& pb) {
  const Polynomial& P = pb.plant.den;
  const int n = P.degree();
  require(n >= 1, "plant.den: expected degree >= 1");
  require(is_monic(P), "plant.den: expected a monic polynomial, leading coefficient " +
                           std::to_string(P.leading()));
  const int nstar = pb.plant.relative_degree();
  require(pb.plant.num.degree() >= 0, "plant.num: expected a nonzero polynomial");
  require(nstar >= 1, "plant: expected a strictly proper transfer function");
  require(pb.P_m.degree() == nstar, "P_m: expected degree " + std::to_string(nstar) +
                                        " (the plant's relative degree), got " +
                                        std::to_string(pb.P_m.degree()));
  require(is_monic(pb.P_m), "P_m: expected a monic polynomial");
  require(is_hurwitz(pb.P_m), "P_m: expected a stable (Hurwitz) polynomial");
  require(pb.Lambda.degree() == n - 1, "Lambda: expected degree " + std::to_string(n - 1) +
                                           " (plant order - 1), got " +
                                           std::to_string(pb.Lambda.degree()));
  require(is_monic(pb.Lambda), "Lambda: expected a monic polynomial");
  require(is_hurwitz(pb.Lambda), "Lambda: expected a stable (Hurwitz) polynomial");

  const double kp = pb.plant.high_frequency_gain();
  const Polynomial kpZ = pb.plant.num;  // k_p Z_a(s)
  const Polynomial Za = kpZ.monic();
  const Polynomial& L = pb.Lambda;

  // Eq. 2.29 moved to one side: sum_i theta1_i s^i P + sum_i theta2_i s^i kpZ + theta0 L kpZ
  //   = L P - L Za P_m. Both products on the right are monic of degree 2n-1, so that
  //   coefficient cancels and powers 0 .. 2n-2 give 2n-1 equations in 2n-1 unknowns.
  const Polynomial rhs = L * P - L * Za * pb.P_m;
  const int m = n - 1;
  const int rows = 2 * n - 1;
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(rows, 2 * m + 1);
  Eigen::VectorXd b(rows);
  std::vector<Polynomial> columns;
  for (int i = 0; i < m; ++i) columns.push_back(Polynomial::monomial(i) * P);
  for (int i = 0; i < m; ++i) columns.push_back(Polynomial::monomial(i) * kpZ);
  columns.push_back(L * kpZ);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < 2 * m + 1; ++c) S(r, c) = columns[static_cast<std::size_t>(c)].coeff(r);
    b(r) = rhs.coeff(r);
  }
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(S);
  require(lu.isInvertible(),
          "plant: expected numerator and denominator without a common root (Eq. 2.29 singular)");
  const Eigen::VectorXd x = lu.solve(b);

  MatchingParameters out;
  out.theta1 = x.head(m);
  out.theta2 = x.segment(m, m);
  out.theta0 = x(2 * m);
  out.k = 1.0 / kp;  // Eq. 2.16
  out.theta4 = 0.0;

  // Residual of Eq. 2.29 itself, as a check on the conditioning of the solve.
  Polynomial theta1_a, theta2_a;
  for (int i = 0; i < m; ++i) {
    theta1_a = theta1_a + Polynomial::monomial(i) * out.theta1(i);
    theta2_a = theta2_a + Polynomial::monomial(i) * out.theta2(i);
  }
  const Polynomial lhs = (L - theta1_a) * P - (theta2_a + L * out.theta0) * kpZ;
  const Polynomial want = L * Za * pb.P_m;
  double max_err = 0.0, max_want = 0.0;
  for (int r = 0; r <= 2 * n - 1; ++r) {
    max_err = std::max(max_err, std::abs(lhs.coeff(r) - want.coeff(r)));
    max_want = std::max(max_want, std::abs(want.coeff(r)));
  }
  out.relative_residual = max_err / max_want;
  return out;
}

}  // namespace fdisim::control::mrac
