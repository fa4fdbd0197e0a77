// SPDX-License-Identifier: MIT
// The pitch tracking of a run (components/record/pitch_tracking.h) on hand-made samples.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "components/record/pitch_tracking.h"

using fdisim::record::PitchTracking;

namespace {
constexpr std::int64_t kS = 1'000'000'000;
}

TEST_CASE("pitch tracking: rms and peak from the first failure, settled from 5 s after each") {
  PitchTracking::Params p;
  p.reference_rad = 0.05;
  p.failure_starts_ns = {10 * kS, 20 * kS};
  PitchTracking t(p);
  // e = 0.2 before the first failure (not counted in rms, peak, settled; it is a loss), then
  // 0.01 over [10, 15), 0.002 over [15, 20), 0.02 over [20, 25), 0.001 over [25, 30].
  for (int k = 0; k <= 30; ++k) {
    const double e = k < 10 ? 0.2 : k < 15 ? 0.01 : k < 20 ? 0.002 : k < 25 ? 0.02 : 0.001;
    t.add(k * kS, p.reference_rad - e);
  }
  CHECK(t.samples() == 21);
  CHECK(t.from_s() == 10.0);
  CHECK(t.peak_rad() == Approx(0.02));
  const double sum = 5 * 1e-4 + 5 * 4e-6 + 5 * 4e-4 + 6 * 1e-6;
  CHECK(t.rms_rad() == Approx(std::sqrt(sum / 21)));
  REQUIRE(t.settled_rad());
  CHECK(*t.settled_rad() == Approx(0.002));  // max of 0.002 (failure 1) and 0.001 (failure 2)
  CHECK(t.lost());                           // the 0.2 rad at t = 0
  CHECK(*t.lost_ns() == 0);
}

TEST_CASE("pitch tracking: no failure, a non-finite pitch, bad parameters") {
  PitchTracking t({});
  t.add(0, 0.01);
  t.add(kS, 0.03);
  CHECK(t.samples() == 2);
  CHECK(t.from_s() == 0.0);
  CHECK_FALSE(t.settled_rad());
  CHECK_FALSE(t.lost());
  t.add(2 * kS, std::numeric_limits<double>::quiet_NaN());
  CHECK(t.lost());
  CHECK(*t.lost_ns() == 2 * kS);
  PitchTracking::Params bad;
  bad.failure_starts_ns = {2, 1};
  CHECK_THROWS_AS(PitchTracking(bad), std::invalid_argument);
  bad = {};
  bad.loss_rad = 0.0;
  CHECK_THROWS_AS(PitchTracking(bad), std::invalid_argument);
}
