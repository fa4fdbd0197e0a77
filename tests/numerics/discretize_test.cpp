// SPDX-License-Identifier: MIT
// The matrix exponential, zero-order hold, Van Loan's process noise and the Euler step against
// closed forms and a direct quadrature.
#include <catch2/catch.hpp>

#include <cmath>

#include "numerics/discretize.h"

using namespace fdisim::numerics;

namespace {

Eigen::MatrixXd scalar(double v) { return Eigen::MatrixXd::Constant(1, 1, v); }

}  // namespace

SCENARIO("The matrix exponential matches closed forms", "[numerics][discretize]") {
  GIVEN("a rotation generator of small and of large norm (the latter needs squaring)") {
    for (double w : {0.3, 7.3, 30.0}) {
      Eigen::MatrixXd M(2, 2);
      M << 0.0, w, -w, 0.0;
      Eigen::MatrixXd want(2, 2);
      want << std::cos(w), std::sin(w), -std::sin(w), std::cos(w);
      INFO("w = " << w);
      CHECK((matrix_exponential(M) - want).norm() < 1e-13 * (1.0 + w));
    }
  }
  GIVEN("a nilpotent Jordan block, whose series ends after three terms") {
    Eigen::MatrixXd N = Eigen::MatrixXd::Zero(3, 3);
    N(0, 1) = 2.0;
    N(1, 2) = 3.0;
    Eigen::MatrixXd want = Eigen::MatrixXd::Identity(3, 3) + N + 0.5 * N * N;
    CHECK((matrix_exponential(N) - want).cwiseAbs().maxCoeff() < 1e-15);
  }
  GIVEN("a diagonal matrix and the zero matrix") {
    const Eigen::Vector3d d(-40.0, 0.5, 3.0);
    const Eigen::MatrixXd E = matrix_exponential(Eigen::MatrixXd(d.asDiagonal()));
    // Squaring amplifies the relative error of a strongly decaying mode (e^-40: 4e-14 here).
    for (int i = 0; i < 3; ++i) CHECK(E(i, i) == Approx(std::exp(d(i))).epsilon(1e-12));
    CHECK((E - Eigen::MatrixXd(E.diagonal().asDiagonal())).isZero(0.0));
    CHECK(matrix_exponential(Eigen::MatrixXd::Zero(4, 4)) == Eigen::MatrixXd::Identity(4, 4));
  }
}

SCENARIO("Zero-order hold of a scalar system and of a double integrator",
         "[numerics][discretize]") {
  GIVEN("x' = a x + b u over dt") {
    const double a = -2.0, b = 3.0, dt = 0.1;
    const DiscreteModel d = zoh_discretize(scalar(a), scalar(b), dt);
    THEN("Phi = e^{a dt}, Gamma = b (e^{a dt} - 1) / a, and nothing else is filled") {
      CHECK(d.Phi(0, 0) == Approx(std::exp(a * dt)).epsilon(1e-14));
      CHECK(d.Gamma(0, 0) == Approx(b * (std::exp(a * dt) - 1.0) / a).epsilon(1e-13));
      CHECK(d.C.size() == 0);
      CHECK(d.Qd.size() == 0);
    }
    THEN("stepping a held input reproduces the continuous step response") {
      double x = 0.0;
      for (int k = 1; k <= 50; ++k) {
        x = d.Phi(0, 0) * x + d.Gamma(0, 0) * 1.0;
        const double t = k * dt;
        CHECK(x == Approx(b / -a * (1.0 - std::exp(a * t))).epsilon(1e-12));
      }
    }
  }
  GIVEN("the double integrator x1' = x2, x2' = u over 2 s") {
    Eigen::MatrixXd A(2, 2), B(2, 1);
    A << 0.0, 1.0, 0.0, 0.0;
    B << 0.0, 1.0;
    const DiscreteModel d = zoh_discretize(A, B, 2.0);
    CHECK(d.Phi(0, 0) == Approx(1.0));
    CHECK(d.Phi(0, 1) == Approx(2.0));
    CHECK(d.Phi(1, 0) == Approx(0.0).margin(1e-15));
    CHECK(d.Gamma(0, 0) == Approx(2.0));  // dt^2 / 2
    CHECK(d.Gamma(1, 0) == Approx(2.0));  // dt
  }
  GIVEN("sizes that do not fit or a step that is not positive") {
    CHECK_THROWS_WITH(zoh_discretize(Eigen::MatrixXd::Zero(2, 3), scalar(1.0), 0.1),
                      Catch::Contains("A: expected a non-empty square matrix"));
    CHECK_THROWS_WITH(zoh_discretize(scalar(1.0), Eigen::MatrixXd::Zero(2, 1), 0.1),
                      Catch::Contains("B: expected 1 rows"));
    CHECK_THROWS_WITH(zoh_discretize(scalar(1.0), scalar(1.0), 0.0), Catch::Contains("dt_s"));
    CHECK_THROWS_AS(van_loan_process_noise(scalar(1.0), Eigen::MatrixXd::Zero(2, 2), 0.1),
                    std::invalid_argument);
  }
}

SCENARIO("Van Loan's process noise equals the integral it stands for", "[numerics][discretize]") {
  GIVEN("a scalar system: Qd = qc (e^{2 a dt} - 1) / (2 a)") {
    const double a = -2.0, qc = 0.5, dt = 0.1;
    const DiscreteModel d = zoh_discretize(scalar(a), scalar(1.0), scalar(qc), dt);
    CHECK(d.Qd(0, 0) == Approx(qc * (std::exp(2.0 * a * dt) - 1.0) / (2.0 * a)).epsilon(1e-12));
  }
  GIVEN("a coupled, lightly damped system with a full density") {
    Eigen::MatrixXd A(3, 3), Qc(3, 3);
    A << -0.5, 4.0, 0.0, -4.0, -0.5, 1.0, 0.2, 0.0, -3.0;
    Qc << 2.0, 0.3, 0.0, 0.3, 1.0, -0.2, 0.0, -0.2, 0.5;
    const double dt = 0.4;
    const Eigen::MatrixXd Qd = van_loan_process_noise(A, Qc, dt);
    // Midpoint rule of int_0^dt e^{A s} Qc e^{A' s} ds with a fine step: error O(h^2).
    const int steps = 4000;
    const double h = dt / steps;
    Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(3, 3);
    for (int i = 0; i < steps; ++i) {
      const Eigen::MatrixXd E = matrix_exponential(A * ((i + 0.5) * h));
      sum += E * Qc * E.transpose() * h;
    }
    THEN("it matches the quadrature and is symmetric") {
      CHECK((Qd - sum).cwiseAbs().maxCoeff() < 1e-7 * sum.cwiseAbs().maxCoeff());
      CHECK(Qd == Qd.transpose());
    }
  }
}

SCENARIO("Euler forward discretisation of a LinearModel (Rupp Eq. 3.37)",
         "[numerics][discretize]") {
  LinearModel m;
  m.A = (Eigen::Matrix2d() << -2.0, 1.0, 0.5, -3.0).finished();
  m.B = (Eigen::Matrix<double, 2, 1>() << 1.0, 2.0).finished();
  m.C = (Eigen::Matrix<double, 1, 2>() << 1.0, -1.0).finished();
  m.state_names = {"x1", "x2"};
  m.input_names = {"u"};
  m.output_names = {"y"};
  const DiscreteModel d = euler_discretize(m, 0.01);
  CHECK(d.Phi == 0.01 * m.A + Eigen::MatrixXd::Identity(2, 2));
  CHECK(d.Gamma == 0.01 * m.B);
  CHECK(d.C == m.C);
  CHECK(d.D == Eigen::MatrixXd::Zero(1, 1));  // empty D validated to zero
  CHECK(d.Qd.size() == 0);
  CHECK_THROWS_WITH(euler_discretize(m, 0.0), Catch::Contains("ts_s"));
  m.output_names.clear();
  CHECK_THROWS_WITH(euler_discretize(m, 0.01), Catch::Contains("output_names"));
}
