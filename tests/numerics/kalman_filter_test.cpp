// SPDX-License-Identifier: MIT
#include <cmath>

#include <catch2/catch.hpp>

#include "numerics/kalman_filter.h"
#include "numerics/random.h"

using namespace fdisim::numerics;

namespace {

KalmanFilter scalar_filter(double a, double q, double R) {
  KalmanFilter::Params p;
  p.model.Phi = Eigen::MatrixXd::Constant(1, 1, a);
  p.model.Gamma = Eigen::MatrixXd::Constant(1, 1, 1.0);
  p.model.C = Eigen::MatrixXd::Constant(1, 1, 1.0);
  p.Gv = Eigen::MatrixXd::Constant(1, 1, 1.0);
  p.Rv = Eigen::MatrixXd::Constant(1, 1, q);
  p.Rr = Eigen::MatrixXd::Constant(1, 1, R);
  p.Sigma0 = Eigen::MatrixXd::Constant(1, 1, 1.0);
  return KalmanFilter(p);
}

// Steady state of Eq. 3.13 and 3.17 for x+ = a x + v, y = x + r: the prediction variance P
// solves P = a^2 P R / (P + R) + q, i.e. P^2 + (R - a^2 R - q) P - q R = 0.
double steady_prediction_variance(double a, double q, double R) {
  const double b = R - a * a * R - q;
  return 0.5 * (-b + std::sqrt(b * b + 4.0 * q * R));
}

}  // namespace

TEST_CASE("Scalar Kalman filter reaches the closed-form steady-state gain") {
  for (const auto& [a, q, R] :
       {std::tuple{0.95, 0.1, 0.5}, std::tuple{1.0, 0.01, 1.0}, std::tuple{0.5, 2.0, 0.1}}) {
    KalmanFilter kf = scalar_filter(a, q, R);
    const Eigen::VectorXd y = Eigen::VectorXd::Zero(1), u = Eigen::VectorXd::Zero(1);
    for (int k = 0; k < 2000; ++k) {
      kf.update(y, u);
      kf.predict(u);
    }
    const double P = steady_prediction_variance(a, q, R);
    kf.update(y, u);
    CHECK(kf.Sigma_predicted()(0, 0) == Approx(P).epsilon(1e-9));
    CHECK(kf.gain()(0, 0) == Approx(P / (P + R)).epsilon(1e-9));                // Eq. 3.14
    CHECK(kf.residual_covariance()(0, 0) == Approx(P + R).epsilon(1e-9));       // Eq. 3.15
    CHECK(kf.Sigma_filtered()(0, 0) == Approx(P * R / (P + R)).epsilon(1e-9));  // Eq. 3.13
  }
}

TEST_CASE("Scalar Kalman filter: the estimation error has the variance it claims") {
  const double a = 0.95, q = 0.1, R = 0.5;
  KalmanFilter kf = scalar_filter(a, q, R);
  fdisim::numerics::RandomStream rng(42);
  double x = 0.0, sum_sq = 0.0, sum_res = 0.0;
  const int steps = 20000;
  const Eigen::VectorXd u = Eigen::VectorXd::Zero(1);
  for (int k = 0; k < steps; ++k) {
    const Eigen::VectorXd y = Eigen::VectorXd::Constant(1, x + std::sqrt(R) * rng.normal());
    kf.update(y, u);
    if (k >= 100) {
      sum_sq += std::pow(x - kf.x_filtered()(0), 2);
      sum_res += kf.residual()(0);
    }
    kf.predict(u);
    x = a * x + std::sqrt(q) * rng.normal();
  }
  const double n = steps - 100;
  const double P = steady_prediction_variance(a, q, R);
  CHECK(sum_sq / n == Approx(P * R / (P + R)).epsilon(0.05));
  CHECK(std::abs(sum_res / n) < 0.02);  // unbiased residual, Eq. 3.5
}

TEST_CASE("The residual density is the Gaussian of Rupp Eq. 3.31") {
  KalmanFilter kf = scalar_filter(0.9, 0.1, 0.5);
  const Eigen::VectorXd y = Eigen::VectorXd::Constant(1, 0.7), u = Eigen::VectorXd::Zero(1);
  kf.update(y, u);
  const double Q = 1.0 + 0.5, r = 0.7;
  CHECK(kf.log_density() == Approx(-0.5 * std::log(2.0 * M_PI * Q) - 0.5 * r * r / Q));
}

TEST_CASE("The Kalman filter refuses inconsistent parameters, naming the field") {
  KalmanFilter::Params p;
  p.model.Phi = Eigen::MatrixXd::Identity(2, 2);
  p.model.Gamma = Eigen::MatrixXd::Ones(2, 1);
  p.model.C = Eigen::MatrixXd::Ones(1, 2);
  p.Rv = Eigen::MatrixXd::Identity(1, 1);
  p.Rr = Eigen::MatrixXd::Zero(1, 1);
  p.Sigma0 = Eigen::MatrixXd::Identity(2, 2);
  CHECK_THROWS_WITH(KalmanFilter(p), Catch::Contains("Rr"));
  p.Rr = Eigen::MatrixXd::Identity(1, 1);
  p.Sigma0 = Eigen::MatrixXd::Identity(3, 3);
  CHECK_THROWS_WITH(KalmanFilter(p), Catch::Contains("Sigma0"));
}
