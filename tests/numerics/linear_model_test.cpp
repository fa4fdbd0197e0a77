// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <limits>

#include "numerics/linear_model.h"

using namespace fdisim::numerics;

namespace {

LinearModel two_state() {
  LinearModel m;
  m.A = (Eigen::Matrix2d() << -2.0, 1.0, 0.0, -3.0).finished();
  m.B = (Eigen::Matrix<double, 2, 2>() << 1.0, 0.5, 2.0, 0.0).finished();
  m.C = (Eigen::Matrix<double, 1, 2>() << 1.0, 1.0).finished();
  m.state_names = {"x1", "x2"};
  m.input_names = {"a", "b"};
  m.output_names = {"y"};
  return m;
}

}  // namespace

TEST_CASE("validated fills an empty D and operating point with zeros") {
  const LinearModel m = validated(two_state(), "test");
  CHECK(m.states() == 2);
  CHECK(m.inputs() == 2);
  CHECK(m.outputs() == 1);
  CHECK(m.D == Eigen::MatrixXd::Zero(1, 2));
  CHECK(m.x_op == Eigen::VectorXd::Zero(2));
  CHECK(m.u_op == Eigen::VectorXd::Zero(2));
  CHECK(m.y_op == Eigen::VectorXd::Zero(1));
}

TEST_CASE("A LinearModel with inconsistent sizes, names or entries is refused, naming the field") {
  LinearModel m = two_state();
  m.B = Eigen::MatrixXd::Zero(3, 2);
  CHECK_THROWS_WITH(validated(m, "test"), Catch::StartsWith("test: B: expected 2 rows"));
  m = two_state();
  m.D = Eigen::MatrixXd::Zero(2, 2);
  CHECK_THROWS_WITH(validated(m, "test"), Catch::Contains("D: expected 1x2"));
  m = two_state();
  m.output_names.pop_back();
  CHECK_THROWS_WITH(validated(m, "test"), Catch::Contains("output_names"));
  m = two_state();
  m.u_op = Eigen::VectorXd::Zero(3);
  CHECK_THROWS_WITH(validated(m, "test"), Catch::Contains("u_op: expected 2 entries"));
  m = two_state();
  m.A(0, 1) = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(validated(m, "test"), Catch::Contains("finite"));
  CHECK_THROWS_WITH(validated(LinearModel{}, "empty"), Catch::Contains("empty: A"));
}
