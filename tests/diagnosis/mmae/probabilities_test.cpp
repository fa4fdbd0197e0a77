// SPDX-License-Identifier: MIT
#include <cmath>

#include <catch2/catch.hpp>

#include "diagnosis/mmae/declaration.h"
#include "diagnosis/mmae/hypothesis_probabilities.h"
#include "numerics/gaussian.h"
#include "numerics/random.h"

using namespace fdisim::diagnosis;
using fdisim::numerics::gaussian_log_density;

namespace {

Eigen::VectorXd scalar_log_densities(const Eigen::VectorXd& r, double Q) {
  Eigen::VectorXd ld(r.size());
  for (Eigen::Index k = 0; k < r.size(); ++k) {
    ld(k) = gaussian_log_density(Eigen::VectorXd::Constant(1, r(k)),
                                 Eigen::MatrixXd::Constant(1, 1, Q));
  }
  return ld;
}

}  // namespace

TEST_CASE("Initial values of Rupp Eq. 3.39-3.40") {
  const Eigen::VectorXd p = initial_probabilities(9, 0, 0.001);
  CHECK(p(0) == Approx(0.992));
  CHECK(p.tail(8).isConstant(0.001));
  CHECK_THROWS_AS(initial_probabilities(9, 9, 0.001), std::invalid_argument);
}

TEST_CASE("Bayes update of Eq. 3.30 on hand-made residuals") {
  Eigen::VectorXd p0(3);
  p0 << 0.98, 0.01, 0.01;
  HypothesisProbabilities hp(p0, 0.001);
  Eigen::VectorXd r(3);
  r << 0.0, 1.0, 2.0;
  hp.update(scalar_log_densities(r, 1.0));
  // p_k ∝ exp(-r_k^2 / 2) p_k (same Q for all, so the normalising constants cancel)
  Eigen::VectorXd w(3);
  w << 0.98, 0.01 * std::exp(-0.5), 0.01 * std::exp(-2.0);
  w /= w.sum();
  CHECK(hp.p().isApprox(w, 1e-12));
  // A hypothesis with the larger residual covariance wins when the residual is large.
  HypothesisProbabilities two(Eigen::Vector2d(0.5, 0.5), 0.0);
  Eigen::Vector2d ld(
      gaussian_log_density(Eigen::VectorXd::Constant(1, 3.0), Eigen::MatrixXd::Constant(1, 1, 1.0)),
      gaussian_log_density(Eigen::VectorXd::Constant(1, 3.0),
                           Eigen::MatrixXd::Constant(1, 1, 9.0)));
  two.update(ld);
  const double f1 = std::exp(-4.5) / std::sqrt(2 * M_PI),
               f2 = std::exp(-0.5) / std::sqrt(18 * M_PI);
  CHECK(two.p()(1) == Approx(f2 / (f1 + f2)));
}

TEST_CASE("The lower limit holds exactly and the probabilities still sum to one") {
  HypothesisProbabilities hp(initial_probabilities(9, 0, 0.001), 0.001);
  Eigen::VectorXd r = Eigen::VectorXd::Zero(9);
  r(0) = 40.0;  // the no-failure filter sees a huge residual: its density underflows
  r(3) = 0.0;
  for (int k = 0; k < 50; ++k) hp.update(scalar_log_densities(r, 1.0));
  CHECK(hp.p()(0) == 0.001);
  CHECK(hp.p().sum() == Approx(1.0).epsilon(1e-14));
  CHECK(hp.p().allFinite());
  // The floored hypothesis comes back as soon as its residual is the smallest again.
  r.setConstant(3.0);
  r(0) = 0.0;
  for (int k = 0; k < 20; ++k) hp.update(scalar_log_densities(r, 1.0));
  CHECK(hp.p()(0) > 0.99);
}

TEST_CASE("The floor rule: floored entries equal the floor, the others keep their ratios") {
  fdisim::numerics::RandomStream rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::VectorXd q(6);
    for (int k = 0; k < 6; ++k) q(k) = std::pow(10.0, -8.0 * rng.uniform());
    const Eigen::VectorXd p = HypothesisProbabilities::apply_floor(q, 0.01);
    REQUIRE(p.sum() == Approx(1.0).epsilon(1e-13));
    REQUIRE(p.minCoeff() >= 0.01 - 1e-15);
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) {
        if (p(i) > 0.01 && p(j) > 0.01) REQUIRE(p(i) / p(j) == Approx(q(i) / q(j)));
        if (p(i) == 0.01 && p(j) > 0.01) REQUIRE(q(i) < q(j));
      }
    }
  }
  // Two passes: flooring the smallest pushes the next one below the floor.
  Eigen::VectorXd q(3);
  q << 0.0, 0.0105, 0.9895;
  const Eigen::VectorXd p = HypothesisProbabilities::apply_floor(q, 0.05);
  CHECK(p(0) == 0.05);
  CHECK(p(1) == 0.05);
  CHECK(p(2) == Approx(0.9));
}

TEST_CASE("Declaration needs the threshold held for the dwell") {
  DeclarationParams dp;
  dp.dwell_steps = 3;
  Declaration d(dp, 0);
  Eigen::VectorXd healthy(3), failed(3), ambiguous(3);
  healthy << 0.98, 0.01, 0.01;
  failed << 0.05, 0.9, 0.05;
  ambiguous << 0.05, 0.5, 0.45;
  d.step(healthy);
  CHECK_FALSE(d.fault_detected());
  d.step(failed);
  d.step(failed);
  CHECK(d.declared() == -1);
  d.step(failed);
  CHECK(d.declared() == 1);
  CHECK(d.fault_detected());
  d.step(ambiguous);  // detected, but nobody above the isolation threshold
  CHECK(d.declared() == -1);
  CHECK(d.fault_detected());
  for (int k = 0; k < 3; ++k) d.step(healthy);
  CHECK_FALSE(d.fault_detected());
  CHECK(d.no_failure_confirmed());
  d.reset(2);
  CHECK(d.declared() == 2);
  dp.isolate_threshold = 0.4;
  CHECK_THROWS_WITH(Declaration(dp, 0), Catch::Contains("isolate_threshold"));
}
