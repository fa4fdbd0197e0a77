// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <Eigen/LU>

#include "diagnosis/mmae/hypothesis.h"
#include "diagnosis/mmae/model_variants.h"
#include "diagnosis/mmae/rupp_model.h"

using namespace fdisim::diagnosis;
using fdisim::numerics::LinearModel;

TEST_CASE("Rupp A.8 equals A.7 without q0 and q3, and matches the legible A.8 entries") {
  const LinearModel full = rupp_a7_model();
  // q0 and q3 (states 3 and 6) influence nothing (App. A.3).
  CHECK(full.A.col(3).isZero());
  CHECK(full.A.col(6).isZero());
  CHECK(full.C.col(3).isZero());
  CHECK(full.C.col(6).isZero());
  const LinearModel m = rupp_a8_model();
  Eigen::MatrixXd A(8, 8);                          // Rupp Eq. A.8, transcribed separately from A.7
  A << -88.0302, 0, 24.5158, 0, 0, 0, -2.47149, 0,  //
      0, -30.4133, 0, 0, 0, 0.0223235, 0, -0.791409,        //
      6.90975, 0, -32.3376, 0, 0, 0, 0.985719, 0,           //
      0.5, 0, 0, 0, 0, 0, 0, 0,                             //
      0, 0.5, 0, 0, 0, 0, 0, 0,                             //
      0, -1.08312, 0, 0, -19.62, -0.0933396, 0, 0.0117212,  //
      1.08312, 0, -38.3988, 19.62, 0, 0, -2.05497, 0,       //
      0, 38.3988, 0, 0, 0, -0.255015, 0, -9.07353;
  CHECK(m.A.isApprox(A, 0.0));
  CHECK(m.B(0, 0) == 88.0302);
  CHECK(m.B(5, 5) == 0.03571);
  // Aileron 2 and rudder 2 are clones with efficiency 0.6 (Eq. 5.16) to the printed digits.
  CHECK(m.B.col(1).isApprox(0.6 * m.B.col(0), 1e-5));
  CHECK(m.B.col(4).isApprox(0.6 * m.B.col(3), 1e-5));
  CHECK(m.C(0, 0) == 1.0);
  CHECK(m.C(1, 0) == 1.0);
  CHECK(m.C(4, 2) == 1.0);
  CHECK(m.C(7, 7) == 1.0);
  CHECK(m.C.sum() == 8.0);
  CHECK(m.y_op(5) == Approx(38.3988));
  CHECK(m.u_op(5) == 50.0);
}

TEST_CASE("Hard failures zero one column of B or one row of C (Rupp Sec. 3.4)") {
  const LinearModel m = rupp_a8_model();
  const LinearModel a = with_failed_actuator(m, rupp::kAileron2);
  CHECK(a.B.col(rupp::kAileron2).isZero());
  CHECK(a.B.col(rupp::kAileron1) == m.B.col(rupp::kAileron1));
  CHECK(a.A == m.A);
  CHECK(a.C == m.C);
  const LinearModel s = with_failed_sensor(m, rupp::kRollRate1);
  CHECK(s.C.row(rupp::kRollRate1).isZero());
  CHECK(s.C.row(rupp::kRollRate2) == m.C.row(rupp::kRollRate2));
  CHECK(s.B == m.B);
  const LinearModel dual = hard_failure_model(m, Hypothesis{{rupp::kAileron1}, {rupp::kYawRate2}});
  CHECK(dual.B.col(rupp::kAileron1).isZero());
  CHECK(dual.C.row(rupp::kYawRate2).isZero());
  CHECK_THROWS_AS(with_failed_actuator(m, 6), std::invalid_argument);
  CHECK_THROWS_AS(with_failed_sensor(m, -1), std::invalid_argument);
}

TEST_CASE("Normalisation x = T_x x_n keeps the input/output map (Rupp App. A.9)") {
  const LinearModel m = rupp_a8_model();
  const Normalization T = rupp_a9_normalization();
  const LinearModel n = normalized(m, T);
  // A_n = T_x^-1 A T_x: p' from v scales by 2 / 0.1.
  CHECK(n.A(0, 6) == Approx(m.A(0, 6) * 2.0 / 0.1));
  CHECK(n.B(0, 0) == Approx(m.B(0, 0) * 0.1 / 0.1));
  CHECK(n.B(5, 5) == Approx(m.B(5, 5) * 1.0 / 5.0));
  // Same physical response: y = T_y C_n T_x^-1 x and x' = T_x A_n T_x^-1 x + T_x B_n T_u^-1 u.
  Eigen::VectorXd x(8), u(6);
  x << 0.1, -0.05, 0.02, 0.01, -0.02, 1.5, -0.7, 0.3;
  u << 0.05, -0.02, 0.01, 0.03, 0.0, 2.0;
  const Eigen::VectorXd x_n = x.cwiseQuotient(T.x_scale);
  const Eigen::VectorXd u_n = u.cwiseQuotient(T.u_scale);
  CHECK((T.y_scale.cwiseProduct(n.C * x_n)).isApprox(m.C * x, 1e-12));
  CHECK((T.x_scale.cwiseProduct(n.A * x_n + n.B * u_n)).isApprox(m.A * x + m.B * u, 1e-12));
}

TEST_CASE("A normalisation that does not fit the model is refused, naming the field") {
  Normalization T = rupp_a9_normalization();
  T.u_scale(2) = 0.0;
  CHECK_THROWS_WITH(normalized(rupp_a8_model(), T), Catch::Contains("u_scale"));
}

TEST_CASE("with_input_lag: a first-order lag per input as extra states, same steady state") {
  LinearModel m;
  m.A = (Eigen::Matrix2d() << -2.0, 1.0, 0.0, -3.0).finished();
  m.B = (Eigen::Matrix<double, 2, 2>() << 1.0, 0.5, 2.0, 0.0).finished();
  m.C = (Eigen::Matrix<double, 1, 2>() << 1.0, 1.0).finished();
  m.D = (Eigen::Matrix<double, 1, 2>() << 0.0, 0.25).finished();
  m.state_names = {"x1", "x2"};
  m.input_names = {"a", "b"};
  m.output_names = {"y"};
  m.u_op = Eigen::Vector2d(0.1, 0.2);
  const LinearModel lag = with_input_lag(m, {0.05, 0.0});  // only input a lagged
  REQUIRE(lag.states() == 3);
  CHECK(lag.state_names.back() == "lag:a");
  CHECK(lag.x_op(2) == Approx(0.1));
  CHECK(lag.A(2, 2) == Approx(-20.0));
  CHECK(lag.B(2, 0) == Approx(20.0));
  CHECK(lag.B.col(1).head(2) == m.B.col(1));  // the unlagged input acts as before
  CHECK(lag.A.block(0, 2, 2, 1) == m.B.col(0));
  // DC gain -C A^-1 B + D unchanged.
  const Eigen::MatrixXd dc = -m.C * m.A.inverse() * m.B + m.D;
  const Eigen::MatrixXd dc_lag = -lag.C * lag.A.inverse() * lag.B + lag.D;
  CHECK(dc_lag.isApprox(dc, 1e-12));
  // A hard failure of the lagged input cuts the lag's input: the surface goes to its op point.
  CHECK(with_failed_actuator(lag, 0).B.col(0).isZero());
  CHECK_THROWS_WITH(with_input_lag(m, {0.05}), Catch::Contains("tau_s"));
}
