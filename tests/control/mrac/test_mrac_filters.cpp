// SPDX-License-Identifier: MIT
// ZOH discretisation of the MRAC filters against the continuous transfer functions.
#include <catch2/catch.hpp>

#include <cmath>
#include <complex>

#include "control/mrac/zoh_filter.h"

using namespace fdisim::control::mrac;

TEST_CASE("ASG a(s)/Lambda(s) with Lambda = (s+10)^3: step response equals the continuous one") {
  // Exact ZOH: with a held step input the samples equal the continuous step response.
  const double a = 10.0, dt = 0.005;
  ZohFilterBank asg(Polynomial::from_real_roots({-a, -a, -a}), 1, dt);
  for (int k = 0; k <= 400; ++k) {
    const double t = k * dt;
    const double e = std::exp(-a * t);
    // Step responses of 1/(s+a)^3, s/(s+a)^3, s^2/(s+a)^3 (the last two: impulse responses of
    // 1/(s+a)^3 and s/(s+a)^3).
    const double y0 = (1.0 - e * (1.0 + a * t + 0.5 * a * a * t * t)) / (a * a * a);
    const double y1 = 0.5 * t * t * e;
    const double y2 = (t - 0.5 * a * t * t) * e;
    INFO("t = " << t);
    CHECK(asg.states()(0, 0) == Approx(y0).margin(1e-15));
    CHECK(asg.states()(1, 0) == Approx(y1).margin(1e-14));
    CHECK(asg.states()(2, 0) == Approx(y2).margin(1e-13));
    asg.advance(1.0);
  }
}

TEST_CASE("Reference model 1/(s+50)^2: frequency response is the continuous one delayed dt/2") {
  // A ZOH discretisation of G(s) behaves as G(jw) e^{-jw dt/2} up to O((w dt)^2) below Nyquist.
  const double dt = 0.005;
  const Polynomial Pm = Polynomial::from_real_roots({-50, -50});
  ZohFilterBank gm(Pm, 1, dt);
  for (double w : {0.1, 1.0, 10.0, 50.0}) {
    const std::complex<double> z = std::exp(std::complex<double>(0.0, w * dt));
    const Eigen::MatrixXcd zI_A =
        z * Eigen::MatrixXcd::Identity(2, 2) - gm.Ad().cast<std::complex<double>>();
    const std::complex<double> hd =
        zI_A.partialPivLu().solve(gm.Bd().cast<std::complex<double>>())(0);
    const std::complex<double> gc = 1.0 / Pm(std::complex<double>(0.0, w));
    const double wdt = w * dt;
    INFO("w = " << w);
    CHECK(std::abs(std::abs(hd) / std::abs(gc) - 1.0) < 0.1 * wdt * wdt + 1e-12);
    CHECK(std::abs(std::arg(hd / gc) + 0.5 * wdt) < 0.1 * wdt * wdt + 1e-12);
  }
  // DC gain exact.
  const Eigen::Matrix2d I = Eigen::Matrix2d::Identity();
  CHECK(((I - gm.Ad()).inverse() * gm.Bd())(0) == Approx(1.0 / 2500.0).epsilon(1e-12));
}

TEST_CASE("A filter bank filters its channels independently") {
  ZohFilterBank bank(Polynomial::from_real_roots({-1}), 3, 0.01);
  ZohFilterBank single(Polynomial::from_real_roots({-1}), 1, 0.01);
  for (int k = 0; k < 50; ++k) {
    bank.advance(Eigen::Vector3d(1.0, -2.0, 0.5 * k));
    single.advance(-2.0);
  }
  CHECK(bank.first_row()(1) == single.first_row()(0));
  CHECK(bank.first_row()(0) == Approx(1.0 - std::exp(-0.5)).epsilon(1e-12));
  CHECK_THROWS_WITH(ZohFilterBank(Polynomial::descending({2.0, 1.0}), 1, 0.01),
                    Catch::Contains("den: expected a monic"));
}
