// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "diagnosis/smac_fdi/response_test.h"

using fdisim::diagnosis::smac_fdi::ResponseTest;

namespace {
constexpr double kPi = 3.14159265358979323846;

ResponseTest::Input sample(double t, double value_axis1, double expected) {
  ResponseTest::Input in;
  in.active = true;
  in.axis = 1;
  in.rates_radps = Eigen::Vector3d(0.3, value_axis1, -0.2);
  in.omega_radps = 2.0 * kPi;
  in.phase_rad = 2.0 * kPi * t;
  in.expected_radps = expected;
  return in;
}
}  // namespace

SCENARIO("The response test reads the amplitude at omega over the expected one (ours)") {
  ResponseTest::Params p;  // 50 Hz, 1 s windows, high-pass 0.5 Hz
  GIVEN("the axis answers a sin(omega t + phi) over an offset and a slow ramp") {
    ResponseTest test(p);
    ResponseTest::Output o;
    const double a = 0.03, expected = 0.02;
    for (int k = 0; k < 400; ++k) {
      const double t = k * p.dt_s;
      o = test.step(sample(t, 0.1 + 0.01 * t + a * std::sin(2.0 * kPi * t + 0.7), expected));
    }
    THEN("rho is a / expected, whatever the phase, with the high-pass's gain removed") {
      CHECK(o.test.samples == 50);
      CHECK(o.test.rho == Approx(a / expected).epsilon(0.03));
      CHECK(o.recovery.rho == Approx(a / expected).epsilon(0.03));
      CHECK(o.test.se < 0.05);  // no noise: only the ramp's leak
    }
    WHEN("the surface stops being excited") {
      o = test.step(ResponseTest::Input{});
      THEN("the windows are empty") {
        CHECK(o.test.samples == 0);
        CHECK(o.test.rho == 0.0);
      }
    }
  }
  GIVEN("the axis carries only white noise of sd sigma") {
    ResponseTest test(p);
    std::mt19937_64 gen(7);
    std::normal_distribution<double> noise(0.0, 0.08);
    double rho_sum = 0.0, se_sum = 0.0, rho2_sum = 0.0;
    int n = 0;
    for (int k = 0; k < 20000; ++k) {
      const auto o = test.step(sample(k * p.dt_s, noise(gen), 0.04));
      if (k % 50 == 49 && k > 200) {  // disjoint windows
        rho_sum += o.test.rho;
        rho2_sum += o.test.rho * o.test.rho;
        se_sum += o.test.se;
        ++n;
      }
    }
    THEN("se is the spread of each component estimate, sigma sqrt(2/N) / expected (derived)") {
      // sd of each of the two components of a: sigma sqrt(2/N) (white noise); rho's mean
      // square is the sum of both: 2 (sigma sqrt(2/N) / (g A))^2, with the high-pass gain g.
      const double se_mean = se_sum / n;
      CHECK(se_mean == Approx(0.08 * std::sqrt(2.0 / 50.0) / 0.04).epsilon(0.15));
      CHECK(std::sqrt(rho2_sum / n) == Approx(std::sqrt(2.0) * se_mean).epsilon(0.15));
      CHECK(rho_sum / n < 1.0);  // far under a healthy surface's ~1
    }
  }
  GIVEN("restart() after a response") {
    ResponseTest test(p);
    for (int k = 0; k < 100; ++k)
      test.step(sample(k * p.dt_s, 0.05 * std::sin(2.0 * kPi * k * p.dt_s), 0.05));
    test.restart();
    const auto o = test.step(sample(2.0, 0.0, 0.05));
    CHECK(o.test.samples == 1);
  }
  GIVEN("the short window") {
    p.window_s = 2.0;
    p.short_window_s = 1.0;
    ResponseTest test(p);
    ResponseTest::Output o;
    // 2 s of response, then 1 s without: the short window sees only the silence.
    for (int k = 0; k < 150; ++k) {
      const double t = k * p.dt_s;
      o = test.step(sample(t, k < 100 ? 0.05 * std::sin(2.0 * kPi * t) : 0.0, 0.05));
    }
    CHECK(o.test.samples == 100);
    CHECK(o.recovery.samples == 50);
    CHECK(o.recovery.rho < 0.3 * o.test.rho);
  }
  GIVEN("bad parameters") {
    p.short_window_s = 2.0;
    CHECK_THROWS_AS(ResponseTest(p), std::invalid_argument);
    p = ResponseTest::Params{};
    p.highpass_hz = 0.0;
    CHECK_THROWS_AS(ResponseTest(p), std::invalid_argument);
  }
}

SCENARIO(
    "The expected amplitude |b| A / hypot(omega, f) of x' = f x + b A sin(omega t) (derived)") {
  // The formula SmacFdi::expected_response_radps uses, against a fine simulation of the
  // one-state system it stands for.
  const double f = -11.9, b = 40.0, A = 0.05, w = 2.0 * kPi, dt = 1e-5;
  double x = 0.0, peak = 0.0;
  for (int k = 0; k < 400000; ++k) {
    const double t = k * dt;
    x += dt * (f * x + b * A * std::sin(w * t));
    if (t > 3.0) peak = std::max(peak, std::abs(x));
  }
  CHECK(peak == Approx(std::abs(b) * A / std::hypot(w, f)).epsilon(0.002));
}
