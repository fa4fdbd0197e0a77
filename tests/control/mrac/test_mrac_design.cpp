// SPDX-License-Identifier: MIT
// The matching solve (Rupp Eq. 2.29), state space -> transfer function and balanced truncation,
// against the thesis's printed numbers (Eq. 2.64, 2.66, 2.68, 2.69, 2.71, 2.74).
#include <catch2/catch.hpp>

#include <cmath>
#include <complex>

#include "control/mrac/balanced_truncation.h"
#include "control/mrac/matching.h"
#include "control/mrac/rupp_pitch_model.h"

using namespace fdisim::control::mrac;

namespace {

double rel_err(double got, double want) { return std::abs(got - want) / std::abs(want); }

void check_rel(const char* name, double got, double want, double tol) {
  INFO(name << " = " << got << ", thesis " << want << ", relative error " << rel_err(got, want));
  CHECK(rel_err(got, want) < tol);
}

/// The balanced truncation of Eq. 2.63 to order 2, summed over the elevator group.
TransferFunction reduced_group_plant() {
  const BalancedTruncation bt = balanced_truncation(rupp_three_elevator_plant(), 2);
  StateSpace red = bt.reduced;
  red.B = bt.reduced.B.rowwise().sum();
  return to_transfer_function(red);
}

/// Eq. 2.69 as printed, times c_u1 + c_u2 + c_u3 = 3 (equal actuation of the group).
TransferFunction printed_reduced_group_plant() {
  return {Polynomial::descending({1.519, 0.2323}) * 3.0,
          Polynomial::descending({1.0, 0.1523, 0.002546})};
}

}  // namespace

TEST_CASE("Polynomial arithmetic and evaluation") {
  const Polynomial p = Polynomial::descending({1.0, 2.0, 3.0});    // s^2 + 2s + 3
  const Polynomial q = Polynomial::from_real_roots({-1.0, -4.0});  // s^2 + 5s + 4
  CHECK(p.degree() == 2);
  CHECK(p.coeff(0) == 3.0);
  const Polynomial pq = p * q;
  CHECK(pq.descending_coefficients() == std::vector<double>{1, 7, 17, 23, 12});
  CHECK((p - q).descending_coefficients() == std::vector<double>{-3, -1});
  CHECK(pq(2.0) == Approx(p(2.0) * q(2.0)));
  CHECK(std::abs(q(std::complex<double>(-4.0, 0.0))) < 1e-15);
  CHECK(Polynomial::descending({2.0, 4.0}).monic().descending_coefficients() ==
        std::vector<double>{1.0, 2.0});
  CHECK(Polynomial::ascending({1.0, 2.0, 1e-20}).trimmed(1e-12).degree() == 1);
  CHECK(Polynomial::descending({1.0, -2.5, 0.0}).to_string() == "s^2 - 2.5 s");
}

TEST_CASE("State space to transfer function of Eq. 2.63 gives Eq. 2.64") {
  const RuppPitchModel m = rupp_pitch_model();
  StateSpace ss{m.A, m.B.col(0), m.C, 0.0};
  const TransferFunction tf = to_transfer_function(ss);
  REQUIRE(tf.den.degree() == 4);
  REQUIRE(tf.relative_degree() == 2);
  // Eq. 2.64 prints four significant digits (153 three), hence 0.15 %.
  const std::vector<double> num{153, 2468, 360.1}, den{1, 110.7, 1620, 237.2, 3.947};
  for (int i = 0; i < 3; ++i) check_rel("num", tf.num.descending_coefficients()[i], num[i], 1.5e-3);
  for (int i = 0; i < 5; ++i) check_rel("den", tf.den.descending_coefficients()[i], den[i], 1.5e-3);
  // The transfer function agrees with C (sI - A)^-1 B at complex frequencies.
  for (double w : {0.01, 1.0, 30.0}) {
    const std::complex<double> s(0.0, w);
    const Eigen::MatrixXcd sIA =
        s * Eigen::MatrixXcd::Identity(4, 4) - m.A.cast<std::complex<double>>();
    const std::complex<double> g =
        (m.C.cast<std::complex<double>>() *
         sIA.partialPivLu().solve(m.B.col(0).cast<std::complex<double>>()))(0);
    CHECK(std::abs(tf(s) - g) < 1e-10 * std::abs(g));
  }
  // Round trip through the controllable canonical form.
  const TransferFunction back = to_transfer_function(controllable_canonical(tf));
  for (int i = 0; i <= 4; ++i) CHECK(back.den.coeff(i) == Approx(tf.den.coeff(i)).epsilon(1e-9));
  for (int i = 0; i <= 2; ++i) CHECK(back.num.coeff(i) == Approx(tf.num.coeff(i)).epsilon(1e-10));
}

TEST_CASE("Balanced truncation of Eq. 2.63 gives Eq. 2.68 and Eq. 2.69") {
  const BalancedTruncation bt = balanced_truncation(rupp_three_elevator_plant(), 2);
  const double hsv[] = {80.2546, 0.9739, 0.0125, 0.0041};  // Eq. 2.68, printed to 3-6 digits
  for (int i = 0; i < 4; ++i) check_rel("HSV", bt.hankel_singular_values(i), hsv[i], 0.01);
  check_rel("HSV 1", bt.hankel_singular_values(0), hsv[0], 1e-5);
  // The balanced realisation's Gramians are equal and diagonal.
  const Eigen::MatrixXd Wc =
      solve_lyapunov(bt.balanced.A, bt.balanced.B * bt.balanced.B.transpose());
  const Eigen::MatrixXd Wo =
      solve_lyapunov(bt.balanced.A.transpose(), bt.balanced.C.transpose() * bt.balanced.C);
  CHECK((Wc - Eigen::MatrixXd(bt.hankel_singular_values.asDiagonal())).norm() < 1e-8);
  CHECK((Wo - Eigen::MatrixXd(bt.hankel_singular_values.asDiagonal())).norm() < 1e-8);

  const TransferFunction g1 = to_transfer_function(bt.reduced, 0);
  REQUIRE(g1.den.degree() == 2);
  REQUIRE(g1.num.degree() == 1);
  const std::vector<double> num{1.519, 0.2323}, den{1, 0.1523, 0.002546};  // Eq. 2.69
  for (int i = 0; i < 2; ++i) check_rel("num", g1.num.descending_coefficients()[i], num[i], 5e-4);
  for (int i = 0; i < 3; ++i) check_rel("den", g1.den.descending_coefficients()[i], den[i], 5e-4);
  // The efficiencies survive the truncation: channel 3 is 1.1 times channel 1 (to the 6 digits
  // of B in Eq. 2.63).
  const TransferFunction g3 = to_transfer_function(bt.reduced, 2);
  CHECK(g3.num.leading() == Approx(1.1 * g1.num.leading()).epsilon(1e-5));
}

TEST_CASE("Matching parameters of the full plant (Eq. 2.63) reproduce Eq. 2.66 within 0.01%") {
  const MatchingParameters m = solve_matching({to_transfer_function(rupp_equal_actuation_plant()),
                                               Polynomial::from_real_roots({-50, -50}),
                                               Polynomial::from_real_roots({-10, -10, -10})});
  REQUIRE(m.theta1.size() == 3);
  const double tol = 1e-4;
  check_rel("theta1_0", m.theta1(0), 954.512, tol);
  check_rel("theta1_1", m.theta1(1), -14.115, tol);
  check_rel("theta1_2", m.theta1(2), -5.4611, tol);
  check_rel("theta2_0", m.theta2(0), -1003.42, tol);
  check_rel("theta2_1", m.theta2(1), -508.725, tol);
  check_rel("theta2_2", m.theta2(2), -28.8334, tol);
  check_rel("theta0", m.theta0, -4.43759, tol);
  check_rel("k", m.k, 0.00217647, tol);
  CHECK(m.theta4 == 0.0);
  CHECK(m.relative_residual < 1e-12);
}

TEST_CASE("Matching parameters of the reduced plant reproduce Eq. 2.71 and Eq. 2.74 within 0.1%") {
  struct Case {
    const char* name;
    TransferFunction plant;
  };
  const Case plants[] = {{"balanced truncation of Eq. 2.63", reduced_group_plant()},
                         {"Eq. 2.69 as printed", printed_reduced_group_plant()}};
  for (const Case& c : plants) {
    INFO(c.name);
    const MatchingParameters a = solve_matching(
        {c.plant, Polynomial::from_real_roots({-1}), Polynomial::from_real_roots({-1})});
    check_rel("theta1 (2.71)", a.theta1(0), 0.847044, 1e-3);
    check_rel("theta2 (2.71)", a.theta2(0), 0.186596, 1e-3);
    check_rel("theta0 (2.71)", a.theta0, -0.405496, 1e-3);
    check_rel("k (2.71)", a.k, 0.21946, 1e-3);
    const MatchingParameters b = solve_matching(
        {c.plant, Polynomial::from_real_roots({-1}), Polynomial::from_real_roots({-10})});
    check_rel("theta1 (2.74)", b.theta1(0), 9.84704, 1e-3);
    check_rel("theta2 (2.74)", b.theta2(0), 21.6123, 1e-3);
    check_rel("theta0 (2.74)", b.theta0, -2.38063, 1e-3);
    check_rel("k (2.74)", b.k, 0.21946, 1e-3);
  }
}

TEST_CASE("With the matching parameters the closed loop equals the reference model (Eq. 2.25)") {
  // An unstable, non-monic-numerator plant of order 3, relative degree 1.
  const TransferFunction plant{Polynomial::descending({2.0, 3.0, 1.0}),
                               Polynomial::descending({1.0, -1.0, 2.0, 0.5})};
  const Polynomial Pm = Polynomial::from_real_roots({-3.0});
  const Polynomial L = Polynomial::from_real_roots({-2.0, -5.0});
  const MatchingParameters m = solve_matching({plant, Pm, L});
  for (double w : {0.0, 0.3, 2.0, 40.0}) {
    const std::complex<double> s(0.1, w);
    std::complex<double> F1 = 0.0, F2 = 0.0;  // Eq. 2.20
    for (int i = 0; i < 2; ++i) {
      F1 += m.theta1(i) * std::pow(s, i) / L(s);
      F2 += m.theta2(i) * std::pow(s, i) / L(s);
    }
    const std::complex<double> G = plant(s);
    const std::complex<double> closed = G * m.k / (1.0 - F1 - F2 * G - m.theta0 * G);
    CHECK(std::abs(closed - 1.0 / Pm(s)) < 1e-10 * std::abs(1.0 / Pm(s)));
  }
}

TEST_CASE("The matching solve rejects problems outside its conditions") {
  const TransferFunction plant = printed_reduced_group_plant();
  const Polynomial ok1 = Polynomial::from_real_roots({-1});
  CHECK_THROWS_WITH(solve_matching({plant, Polynomial::from_real_roots({-1, -2}), ok1}),
                    Catch::Contains("P_m: expected degree 1"));
  CHECK_THROWS_WITH(solve_matching({plant, ok1, Polynomial::from_real_roots({-1, -2})}),
                    Catch::Contains("Lambda: expected degree 1"));
  CHECK_THROWS_WITH(solve_matching({plant, ok1, Polynomial::from_real_roots({2})}),
                    Catch::Contains("Lambda: expected a stable"));
  // Numerator and denominator share the root -1: Eq. 2.29 has no unique solution.
  const TransferFunction common{Polynomial::from_real_roots({-1}),
                                Polynomial::from_real_roots({-1, -2})};
  CHECK_THROWS_WITH(solve_matching({common, ok1, ok1}), Catch::Contains("common root"));
}
