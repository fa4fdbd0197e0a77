// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <cmath>

#include <Eigen/Eigenvalues>

#include "numerics/dare.h"

using namespace fdisim::numerics;

SCENARIO("The DARE solver matches the scalar closed form", "[numerics][dare]") {
  // Scalar: x = a^2 x - a^2 b^2 x^2 / (r + b^2 x) + q  <=>
  // b^2 x^2 + (r (1 - a^2) - q b^2) x - q r = 0, positive root.
  for (double a : {0.5, 0.99, 1.0, 1.7}) {
    const double b = 0.8, q = 0.3, r = 2.0;
    const double B = r * (1.0 - a * a) - q * b * b;
    const double expected = (-B + std::sqrt(B * B + 4.0 * b * b * q * r)) / (2.0 * b * b);
    const DareSolution s =
        solve_dare(Eigen::MatrixXd::Constant(1, 1, a), Eigen::MatrixXd::Constant(1, 1, b),
                   Eigen::MatrixXd::Constant(1, 1, q), Eigen::MatrixXd::Constant(1, 1, r));
    CHECK(s.converged);
    CHECK(s.X(0, 0) == Approx(expected).epsilon(1e-12));
  }
}

SCENARIO("The DARE solution of a coupled system has a vanishing residual", "[numerics][dare]") {
  Eigen::MatrixXd A(3, 3), B(3, 2), Q(3, 3), R(2, 2);
  A << 1.1, 0.2, 0.0, -0.3, 0.9, 0.4, 0.0, 0.1, 1.05;  // unstable
  B << 1.0, 0.0, 0.5, 0.2, 0.0, 1.0;
  Q << 2.0, 0.1, 0.0, 0.1, 1.0, 0.0, 0.0, 0.0, 0.5;
  R << 1.0, 0.2, 0.2, 0.5;
  const DareSolution s = solve_dare(A, B, Q, R);
  REQUIRE(s.converged);
  CHECK(s.residual < 1e-10);
  CHECK(dare_residual(A, B, Q, R, s.X) == Approx(s.residual));
  THEN("X is symmetric positive definite and the closed loop is stable") {
    CHECK(s.X == s.X.transpose());
    CHECK(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(s.X).eigenvalues().minCoeff() > 0.0);
    const Eigen::MatrixXd K = (R + B.transpose() * s.X * B).inverse() * B.transpose() * s.X * A;
    CHECK((A - B * K).eigenvalues().cwiseAbs().maxCoeff() < 1.0);
  }
  WHEN("a wrong guess is checked") {
    THEN("the residual is not small") { CHECK(dare_residual(A, B, Q, R, Q) > 0.1); }
  }
  CHECK_THROWS_AS(solve_dare(A, B, Q, Eigen::MatrixXd::Zero(2, 2)), std::invalid_argument);
  CHECK_THROWS_AS(solve_dare(A, B.topRows(2), Q, R), std::invalid_argument);
}
