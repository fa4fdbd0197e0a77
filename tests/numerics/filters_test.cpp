// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <cmath>

#include "numerics/low_pass.h"
#include "numerics/moving_average.h"
#include "numerics/units.h"

using namespace fdisim::numerics;

SCENARIO("The first-order low-pass samples the continuous step response", "[numerics][filters]") {
  const double fc = 2.0, dt = 0.01;
  LowPass lp(fc, dt, "test");
  const double tau = 1.0 / (2.0 * kPi * fc);
  CHECK(lp.gain() == Approx(1.0 - std::exp(-dt / tau)).epsilon(1e-14));
  double y = 0.0;
  for (int k = 1; k <= 100; ++k) {
    y = lp.step(1.0);
    CHECK(y == Approx(1.0 - std::exp(-k * dt / tau)).epsilon(1e-12));
  }
  CHECK(lp.value() == y);
  lp.reset(-3.0);
  CHECK(lp.value() == -3.0);
  CHECK_THROWS_WITH(LowPass(0.0, dt, "FaultDetector.f1_hz"),
                    Catch::StartsWith("FaultDetector.f1_hz"));
  CHECK_THROWS_AS(LowPass(fc, 0.0, "test"), std::invalid_argument);
}

SCENARIO("The moving average covers the last `window` samples", "[numerics][filters]") {
  using Average = MovingAverage<3>;
  Average avg(10, "test.window");
  Average::Vector last;
  for (int k = 1; k <= 15; ++k) last = avg.step(Average::Vector::Constant(k));
  CHECK(last[0] == Approx((6.0 + 15.0) / 2.0));  // mean of 6..15
  Average fresh(10, "test.window");
  CHECK(fresh.step(Average::Vector(4.0, 2.0, -1.0)) == Average::Vector(4.0, 2.0, -1.0));
  CHECK(fresh.step(Average::Vector(0.0, 0.0, 1.0)) == Average::Vector(2.0, 1.0, 0.0));
  CHECK(Average(Average::max_window, "w").window() == Average::max_window);
  CHECK_THROWS_WITH(Average(0, "sfdi.moving_average_window"),
                    "sfdi.moving_average_window must be in [1, 64], found 0");
  CHECK_THROWS_AS(Average(Average::max_window + 1, "w"), std::invalid_argument);
}
