// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "diagnosis/smac_fdi/fault_detector.h"
#include "numerics/random.h"

using fdisim::diagnosis::smac_fdi::FaultDetector;

SCENARIO("LP1, Eq. (5) and LP2 of the fault detector (Sec. 3.2)") {
  FaultDetector::Params p;
  p.arm_s = 0.0;
  FaultDetector det(p);
  const double a = 1.0 - std::exp(-2.0 * 3.14159265358979323846 * 0.4 * 0.02);
  GIVEN("a step of residuals (0.1, -0.05, 0.02) rad/s") {
    const Eigen::Vector3d res(0.1, -0.05, 0.02);
    auto o = det.step({res});
    THEN("the first sample is one low-pass gain of it, and Gamma1 the sum of magnitudes") {
      CHECK((o.lp1_residual_radps - a * res).norm() < 1e-15);
      CHECK(o.gamma1_radps == Approx(a * 0.17).epsilon(1e-12));
      CHECK(o.gamma2_radps == Approx(a * a * 0.17).epsilon(1e-12));
    }
    THEN("after one time constant (0.4 s) LP1 reaches 1 - e^-1 of the step") {
      for (int i = 1; i < 20; ++i) o = det.step({res});
      CHECK(o.lp1_residual_radps.x() == Approx(0.1 * (1.0 - std::pow(1.0 - a, 20))));
      CHECK(1.0 - std::pow(1.0 - a, 20) == Approx(1.0 - std::exp(-2.0 * 3.14159265 * 0.4 * 0.4)));
    }
    THEN("ThereIsaFault rises when Gamma2 passes 0.025 rad/s, and only then") {
      int first = -1;
      for (int i = 1; i < 200; ++i) {
        o = det.step({res});
        if (o.fault_detected && first < 0) first = i;
        CHECK(o.fault_detected == (o.gamma2_radps > 0.025));
      }
      CHECK(first > 0);
      CHECK(o.gamma2_radps == Approx(0.17).epsilon(1e-3));
    }
  }
  GIVEN("a 1 Hz residual of zero mean (an excitation on a healthy surface)") {
    double peak = 0.0;
    for (int i = 0; i < 500; ++i) {
      const double s = 0.02 * std::sin(2.0 * 3.14159265358979323846 * i * 0.02);
      peak = std::max(peak, det.step({Eigen::Vector3d(s, 0.0, 0.0)}).gamma2_radps);
    }
    THEN("LP1 and LP2 keep Gamma2 well under the threshold") { CHECK(peak < 0.01); }
  }
}

SCENARIO("Hysteresis: once raised, the alarm holds until Gamma2 is under the release level") {
  // A residual that lifts Gamma2 to ~0.03 rad/s, then one that lets it settle at ~0.022:
  // under the threshold 0.025 but above 0.8 x 0.025 = 0.020.
  auto run = [](double release_fraction) {
    FaultDetector::Params p;
    p.arm_s = 0.0;
    p.release_fraction = release_fraction;
    FaultDetector det(p);
    for (int i = 0; i < 400; ++i) det.step({Eigen::Vector3d(0.03, 0.0, 0.0)});
    REQUIRE(det.last().fault_detected);
    for (int i = 0; i < 400; ++i) det.step({Eigen::Vector3d(0.022, 0.0, 0.0)});
    REQUIRE(det.last().gamma2_radps == Approx(0.022).epsilon(1e-3));
    const bool held = det.last().fault_detected;
    for (int i = 0; i < 400; ++i) det.step({Eigen::Vector3d(0.019, 0.0, 0.0)});
    return std::make_pair(held, det.last().fault_detected);
  };
  THEN("with release_fraction 1 (the paper) it clears as soon as Gamma2 is under 0.025") {
    CHECK(run(1.0) == std::make_pair(false, false));
  }
  THEN("with 0.8 it holds at 0.022 and clears under 0.020") {
    CHECK(run(0.8) == std::make_pair(true, false));
  }
  THEN("release_fraction must be in (0, 1]") {
    FaultDetector::Params p;
    p.release_fraction = 0.0;
    CHECK_THROWS_AS(FaultDetector(p), std::invalid_argument);
    p.release_fraction = 1.2;
    CHECK_THROWS_AS(FaultDetector(p), std::invalid_argument);
  }
}

SCENARIO("The detector is held low while it arms") {
  FaultDetector::Params p;
  p.arm_s = 1.0;
  FaultDetector det(p);
  for (int i = 0; i < 50; ++i)
    CHECK_FALSE(det.step({Eigen::Vector3d(1.0, 1.0, 1.0)}).fault_detected);
  CHECK(det.step({Eigen::Vector3d(1.0, 1.0, 1.0)}).fault_detected);
  p.f1_hz = 0.0;
  CHECK_THROWS_WITH(FaultDetector(p), Catch::Contains("f1_hz"));
}

SCENARIO("The adaptive threshold (Remark 1) follows the fault-free residual level") {
  FaultDetector::Params p;
  p.arm_s = 0.0;
  p.experimental.adaptive_gain = 1.5;
  p.experimental.adaptive_f_hz = 0.05;
  FaultDetector det(p);
  CHECK(det.threshold_radps() == p.gamma2_threshold_radps);
  GIVEN("a residual level that rises from quiet to windy") {
    // 0.005 rad/s on each axis: Gamma2 settles at 0.015, under the fixed 0.025.
    for (int i = 0; i < 2000; ++i) det.step({Eigen::Vector3d::Constant(0.005)});
    THEN("in quiet air the fixed value is the floor") {
      CHECK(det.threshold_radps() == p.gamma2_threshold_radps);
    }
    // 0.01 rad/s: Gamma2 0.03 would alarm with the fixed value; the slow level rises first
    // only if the rise is slower than LP2. A step is not: it alarms and freezes the level.
    FaultDetector slow(p);
    double level = 0.0;
    bool alarm = false;
    for (int i = 0; i < 20000; ++i) {
      level = std::min(0.01, 0.005 + 0.005 * i / 15000.0);  // over 300 s
      alarm = slow.step({Eigen::Vector3d::Constant(level)}).fault_detected || alarm;
    }
    THEN("a slowly growing disturbance raises the threshold without an alarm") {
      CHECK_FALSE(alarm);
      CHECK(slow.threshold_radps() == Approx(1.5 * 0.03).epsilon(0.02));
    }
    const double before = det.threshold_radps();
    int alarms = 0;
    for (int i = 0; i < 500; ++i)
      alarms += det.step({Eigen::Vector3d::Constant(0.02)}).fault_detected;
    THEN("a fault-sized step alarms, and the threshold stays frozen while it does") {
      CHECK(alarms > 400);
      CHECK(det.threshold_radps() == Approx(before).margin(0.002));
    }
  }
  p.experimental.adaptive_gain = -1.0;
  CHECK_THROWS_WITH(FaultDetector(p), Catch::Contains("adaptive_gain"));
}

SCENARIO("The normalised statistic: each axis in units of its own fault-free spread") {
  FaultDetector::Params p;
  p.arm_s = 10.0;
  p.normalized = true;
  p.norm_threshold = 6.5;
  // White residuals, roll shaken 10x more than pitch and yaw (turbulence on the roll axis).
  const Eigen::Vector3d sigma(0.5, 0.05, 0.05);
  fdisim::numerics::RandomStream rng(7);
  auto noise = [&] {
    return Eigen::Vector3d(sigma.x() * rng.normal(), sigma.y() * rng.normal(),
                           sigma.z() * rng.normal());
  };
  FaultDetector det(p);
  int alarms = 0;
  for (int i = 0; i < 15000; ++i) {  // 300 s
    const Eigen::Vector3d r = noise();
    alarms += det.step({r}).fault_detected;
  }
  // LP1 of white noise: variance sigma^2 a / (2 - a).
  const double a = 1.0 - std::exp(-2.0 * 3.14159265358979323846 * 0.4 * 0.02);
  const Eigen::Vector3d lp1_sigma = sigma * std::sqrt(a / (2.0 - a));
  THEN("it learns the spread of LP1 per axis and stays quiet") {
    CHECK(alarms == 0);
    for (int i = 0; i < 3; ++i) {
      CHECK(det.spread_radps()[i] == Approx(lp1_sigma[i]).epsilon(0.15));
    }
    CHECK(det.last().gamma2_radps == Approx(2.4).epsilon(0.4));
  }
  GIVEN("a pitch bias of 8 pitch spreads, about 0.8 roll spreads") {
    const Eigen::Vector3d bias(0.0, 8.0 * lp1_sigma.y(), 0.0);
    int first = -1;
    for (int i = 0; i < 250; ++i) {
      if (det.step({noise() + bias}).fault_detected && first < 0) first = i;
    }
    THEN("it is flagged within 2 s, and the spread is not learned while it is") {
      CHECK(first >= 0);
      CHECK(first < 100);
      CHECK(det.spread_radps().y() == Approx(lp1_sigma.y()).epsilon(0.15));
    }
  }
  p.norm_learn_below = 0.0;
  CHECK_THROWS_WITH(FaultDetector(p), Catch::Contains("norm_learn_below"));
}

SCENARIO("norm_average_s: the spread is a plain average only over the start (option)") {
  // A fault that stays under norm_learn_below x threshold is learned. Without the option the
  // spread is a plain average for the first 1 / (2 pi f dt) samples (160 s at 0.001 Hz), and a
  // fault then weighs as much as the fault-free flight before it.
  auto run = [](double average_s) {
    FaultDetector::Params p;
    p.arm_s = 10.0;
    p.normalized = true;
    p.norm_threshold = 1e6;  // never flagged: every sample is learned
    p.norm_average_s = average_s;
    p.norm_learn_hz = 0.001;
    FaultDetector det(p);
    fdisim::numerics::RandomStream rng(3);
    const double sigma = 0.1;
    auto residual = [&](double roll_factor) {
      // One draw per statement: the order of the draws must not depend on the compiler.
      const double p_radps = roll_factor * sigma * rng.normal();
      const double q_radps = sigma * rng.normal();
      const double r_radps = sigma * rng.normal();
      return Eigen::Vector3d(p_radps, q_radps, r_radps);
    };
    for (int i = 0; i < 500; ++i) det.step({residual(1.0)});  // 10 s fault-free
    const double before = det.spread_radps().x();
    // 30 s of a roll residual 3x the fault-free one.
    for (int i = 0; i < 1500; ++i) det.step({residual(3.0)});
    return det.spread_radps().x() / before;
  };
  const double plain = run(0.0);
  const double slow = run(10.0);
  THEN("with it the 30 s that follow move s_p only at the forgetting rate") {
    // Plain average: s^2 -> (500 + 9 x 1500) / 2000 s^2 (the clip at 3 s bounds it a little).
    CHECK(plain > 2.0);
    // Forgetting weight 1 - exp(-2 pi 0.001 0.02) over 1500 samples: 17 % of the way to the
    // fault's (clipped) mean square.
    CHECK(slow < 1.5);
    CHECK(slow > 1.1);
  }
  THEN("0 is the default and a negative value is refused") {
    CHECK(FaultDetector::Params{}.norm_average_s == 0.0);
    FaultDetector::Params p;
    p.norm_average_s = -1.0;
    CHECK_THROWS_WITH(FaultDetector(p), Catch::Contains("norm_average_s"));
  }
}
