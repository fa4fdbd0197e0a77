// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "numerics/chi_square.h"
#include "numerics/gaussian.h"
#include "numerics/units.h"

using namespace fdisim::numerics;

TEST_CASE("Chi-square upper tail and quantile against tabulated values") {
  // Tabulated chi-square quantiles (e.g. NIST/SEMATECH e-Handbook, Table 1.3.6.7.4).
  CHECK(chi_square_quantile_upper(1.0, 0.05) == Approx(3.841459).epsilon(1e-6));
  CHECK(chi_square_quantile_upper(2.0, 0.01) == Approx(9.210340).epsilon(1e-6));
  CHECK(chi_square_quantile_upper(8.0, 0.001) == Approx(26.124).epsilon(1e-4));
  CHECK(chi_square_quantile_upper(40.0, 0.001) == Approx(73.402).epsilon(1e-4));
  CHECK(chi_square_quantile_upper(100.0, 0.05) == Approx(124.342).epsilon(1e-4));
  // Two degrees of freedom: the tail is exp(-x/2) in closed form.
  for (double x : {0.1, 1.0, 5.0, 30.0}) {
    CHECK(chi_square_upper_tail(2.0, x) == Approx(std::exp(-0.5 * x)).epsilon(1e-12));
  }
  CHECK(chi_square_upper_tail(3.0, 0.0) == 1.0);
  CHECK_THROWS_AS(chi_square_upper_tail(0.0, 1.0), std::invalid_argument);
  CHECK_THROWS_AS(chi_square_quantile_upper(3.0, 0.0), std::invalid_argument);
  CHECK_THROWS_AS(chi_square_quantile_upper(3.0, 1.0), std::invalid_argument);
}

TEST_CASE("Gaussian log density in two dimensions, and of a covariance that is not positive") {
  Eigen::MatrixXd Q(2, 2);
  Q << 2.0, 0.5, 0.5, 1.0;
  Eigen::VectorXd r(2);
  r << 0.3, -1.2;
  const double expected = std::log(1.0 / (2.0 * kPi * std::sqrt(Q.determinant())) *
                                   std::exp(-0.5 * r.dot(Q.inverse() * r)));
  CHECK(gaussian_log_density(r, Q) == Approx(expected).epsilon(1e-12));
  // Far out in the tail the density underflows; its log does not.
  const double far = gaussian_log_density(Eigen::VectorXd::Constant(1, 60.0),
                                          Eigen::MatrixXd::Constant(1, 1, 1.0));
  CHECK(far == Approx(-0.5 * std::log(2.0 * kPi) - 1800.0).epsilon(1e-14));
  CHECK(gaussian_log_density(r, Eigen::MatrixXd(-Q)) == -std::numeric_limits<double>::infinity());
}
