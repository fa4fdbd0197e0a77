// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <cmath>

#include "diagnosis/smac_fdi/actuator_health_evaluator.h"
#include "numerics/random.h"
#include "numerics/units.h"

using fdisim::diagnosis::smac_fdi::ActuatorHealthEvaluator;
using fdisim::model::SurfaceVector;

namespace {

using fdisim::numerics::kPi;
constexpr double kA = 2.0 * kPi / 180.0;  // Remark 2
constexpr int kLambda = 5;

ActuatorHealthEvaluator::Params params() {
  ActuatorHealthEvaluator::Params p;
  p.f1_hz = 0.1;  // mean tracker well below the 1 Hz excitation
  p.f3_hz = 0.25;
  ActuatorHealthEvaluator::Channel c;
  c.lambda_steps = kLambda;
  p.channels.assign(2, c);
  return p;
}

double delta_s(int k) { return k < 0 ? 0.0 : kA * std::sin(2.0 * kPi * k * 0.02); }

// An input without the coherent detector's references (rectified channels do not read them).
ActuatorHealthEvaluator::Input in(const SurfaceVector& cmd, const SurfaceVector& ex) {
  return {cmd, ex, SurfaceVector(), SurfaceVector()};
}

// Mean of Lambda_0 over the last 5 s of 30 s of excitation on surface 0, whose command is
// `command(k)`. The excitation's phasor is given too (only coherent channels read it).
template <class Command>
double steady_lambda(ActuatorHealthEvaluator& ahe, Command command) {
  double sum = 0.0;
  int n = 0;
  for (int k = 0; k < 1500; ++k) {
    SurfaceVector cmd(2), ex(2), s = SurfaceVector::Zero(2), c = SurfaceVector::Zero(2);
    cmd << command(k), 0.03;
    ex << delta_s(k), 0.0;
    s[0] = std::sin(2.0 * kPi * k * 0.02);
    c[0] = std::cos(2.0 * kPi * k * 0.02);
    const double L = ahe.step({cmd, ex, s, c}).lambda_rad[0];
    if (k >= 1250) {
      sum += L;
      ++n;
    }
  }
  return sum / n;
}

}  // namespace

SCENARIO("AHE on a failed surface: the controller does not answer (Sec. 3.4.1)") {
  ActuatorHealthEvaluator ahe(params());
  const double L = steady_lambda(ahe, [](int) { return -0.04; });  // stuck: command at trim
  THEN("Lambda tends to 2A/pi (Eq. 20)") { CHECK(L == Approx(2.0 * kA / kPi).epsilon(0.05)); }
}

SCENARIO("AHE on a healthy surface: the command answers in opposite phase (Sec. 3.4.2)") {
  ActuatorHealthEvaluator ahe(params());
  const double L = steady_lambda(ahe, [](int k) { return -0.04 - delta_s(k - kLambda); });
  THEN("Lambda stays far below the failed value and the 0.01 rad threshold") {
    CHECK(L < 0.2 * 2.0 * kA / kPi);
    CHECK(L < 0.01);
  }
  AND_WHEN("lambda is wrong by a quarter period") {
    ActuatorHealthEvaluator wrong(params());
    const double Lw = steady_lambda(wrong, [](int k) { return -0.04 - delta_s(k - kLambda - 12); });
    THEN("the cancellation is lost") { CHECK(Lw > 0.01); }
  }
}

SCENARIO("An AHE channel can watch a weighted sum of commands (group-equivalent signal)") {
  auto p = params();
  SurfaceVector w = SurfaceVector::Zero(2);
  w[1] = -1.0;
  w[0] = 1.0;
  p.channels[0].weights = w;  // surface 1 acts with the opposite sign
  ActuatorHealthEvaluator ahe(p);
  // Each surface takes half of the compensation, as the autopilot's allocator does.
  double sum = 0.0;
  for (int k = 0; k < 1500; ++k) {
    SurfaceVector cmd(2), ex(2);
    cmd << -0.5 * delta_s(k - kLambda), 0.5 * delta_s(k - kLambda);
    ex << delta_s(k), 0.0;
    const double L = ahe.step(in(cmd, ex)).lambda_rad[0];
    if (k >= 1250) sum += L / 250.0;
  }
  CHECK(sum < 0.2 * 2.0 * kA / kPi);
}

SCENARIO("AHE parameters are validated") {
  auto p = params();
  p.channels[1].lambda_steps = 0;
  CHECK_THROWS_WITH(ActuatorHealthEvaluator(p), Catch::Contains("lambda_steps"));
  p = params();
  p.channels[0].weights = SurfaceVector::Zero(3);
  CHECK_THROWS_WITH(ActuatorHealthEvaluator(p), Catch::Contains("weights"));
}

TEST_CASE("AHE: a channel's own f_i3 (option), 0 takes f3_hz") {
  ActuatorHealthEvaluator::Params p = params();
  p.channels[1].f3_hz = 0.05;
  ActuatorHealthEvaluator ahe(p);
  SurfaceVector cmd = SurfaceVector::Zero(2), ex(2);
  ahe.step(in(cmd, SurfaceVector::Zero(2)));  // seeds the mean trackers at 0
  ex << kA, kA;
  const SurfaceVector L = ahe.step(in(cmd, ex)).lambda_rad;  // lambda 5: delta_s not yet delayed in
  for (int k = 0; k < kLambda; ++k) ahe.step(in(cmd, ex));
  const SurfaceVector L2 = ahe.step(in(cmd, ex)).lambda_rad;
  CHECK(L[0] == 0.0);
  // First-order low-pass of a step of size A after its first samples: the 0.05 Hz channel
  // moves by about a fifth of the 0.25 Hz one.
  CHECK(L2[0] > 0.0);
  CHECK(L2[1] > 0.0);
  CHECK(L2[1] / L2[0] == Approx(0.05 / 0.25).epsilon(0.05));
  p.channels[1].f3_hz = -0.1;
  CHECK_THROWS_AS(ActuatorHealthEvaluator(p), std::invalid_argument);
}

namespace {

using Detector = ActuatorHealthEvaluator::Detector;

// steady_lambda of a channel with `detector`, its command `command(k)` plus `noise_sd` of white
// noise (a fixed seed).
template <class Command>
double steady_lambda_with_noise(Detector detector, double noise_sd, Command command) {
  ActuatorHealthEvaluator::Params p = params();
  p.channels[0].detector = detector;
  ActuatorHealthEvaluator ahe(p);
  fdisim::numerics::RandomStream rng(12345);
  return steady_lambda(ahe, [&](int k) { return command(k) + noise_sd * rng.normal(); });
}

}  // namespace

SCENARIO("The coherent AHE detector (option) reads Eq. (17)'s scale and rejects command noise") {
  const double stuck = 2.0 * kA / kPi;  // Eq. (20)
  auto healthy = [](int k) { return -0.04 - delta_s(k - kLambda); };
  auto failed = [](int) { return -0.04; };
  WHEN("there is no noise") {
    THEN("a stuck surface reads 2A/pi, as with Eq. (17)") {
      CHECK(steady_lambda_with_noise(Detector::coherent, 0.0, failed) ==
            Approx(stuck).epsilon(0.05));
    }
    THEN("a healthy surface's opposite-phase answer cancels") {
      // What is left is the mean tracker's own 1 Hz ripple (f_i1 0.1 Hz passes ~10 %), as
      // with Eq. (17).
      CHECK(steady_lambda_with_noise(Detector::coherent, 0.0, healthy) < 0.15 * stuck);
    }
  }
  WHEN("the command carries white noise of the excitation's amplitude") {
    const double rectified = steady_lambda_with_noise(Detector::rectified, kA, healthy);
    const double coherent = steady_lambda_with_noise(Detector::coherent, kA, healthy);
    THEN("Eq. (17) rectifies it into a healthy Lambda near the stuck one's") {
      CHECK(rectified > 0.8 * stuck);
    }
    THEN("the coherent detector keeps the healthy surface far below it") {
      CHECK(coherent < 0.25 * stuck);
    }
    THEN("and still reads a stuck surface at 2A/pi") {
      CHECK(steady_lambda_with_noise(Detector::coherent, kA, failed) ==
            Approx(stuck).epsilon(0.15));
    }
  }
}

TEST_CASE("AHE coherent channel: unexcited it decays to 0; without references it holds") {
  ActuatorHealthEvaluator::Params p = params();
  p.channels[0].detector = Detector::coherent;
  ActuatorHealthEvaluator ahe(p);
  SurfaceVector cmd = SurfaceVector::Zero(2), ex = SurfaceVector::Zero(2);
  SurfaceVector s = SurfaceVector::Zero(2), c = SurfaceVector::Zero(2);
  double L = 0.0;
  for (int k = 0; k < 200; ++k) {  // 4 s excited, the command not answering
    ex[0] = delta_s(k);
    s[0] = std::sin(2.0 * kPi * k * 0.02);
    c[0] = std::cos(2.0 * kPi * k * 0.02);
    L = ahe.step({cmd, ex, s, c}).lambda_rad[0];
  }
  REQUIRE(L > 0.5 * 2.0 * kA / kPi);
  // No references (e.g. a caller that never excites): bad data, Lambda held.
  CHECK(ahe.step(in(cmd, ex)).lambda_rad[0] == L);
  ex.setZero();
  s.setZero();
  c.setZero();
  for (int k = 0; k < 1000; ++k) L = ahe.step({cmd, ex, s, c}).lambda_rad[0];
  CHECK(L < 1e-4);  // 20 s at f_i3 0.25 Hz
}
