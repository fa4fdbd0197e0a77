// SPDX-License-Identifier: MIT
// The lock-in health evaluation (lock_in_health_evaluator.h) on synthetic signals: a healthy,
// a stuck, and a healthy surface whose partner is stuck, with broadband noise; and its input
// from the model (lock_in_sample).
#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>

#include "diagnosis/smac_fdi/lock_in_health_evaluator.h"
#include "diagnosis/smac_fdi/smac_fdi_setup.h"
#include "numerics/random.h"
#include "numerics/units.h"
#include "tests/support/smac_aircraft.h"

namespace sf = fdisim::diagnosis::smac_fdi;
using Verdict = sf::LockInHealthEvaluator::Verdict;

namespace {

using fdisim::numerics::kPi;
constexpr double kDt = 0.02;
constexpr double kW = 2.0 * kPi * 2.5;  // 20 steps per period

enum class Truth { healthy, stuck, partner_stuck };

// Feeds `steps` samples of one test: the surface's modelled share r = b (c + s) with the
// excitation s = A sin(w t) and the loop's reaction c (a quarter of s, lagging 60 deg), the
// partner's share r_p = b c' (the reaction commanded to it: as large as s, lagging 45 deg), and the
// equation error e = -(what does not act) + model error (10 % of r) + white noise of `noise`
// [rad/s].
sf::LockInHealthEvaluator::Output run(Truth truth, double noise, int steps,
                                      sf::LockInHealthEvaluator::Params p = {},
                                      std::uint64_t seed = 7) {
  p.omega_radps = kW;
  sf::LockInHealthEvaluator ev(p);
  fdisim::numerics::RandomStream rng(seed);
  const double b_dt = 0.02 * 10.0 * 0.1;  // Ts x 10 rad/s^2 per rad x 0.1 rad
  sf::LockInHealthEvaluator::Output o;
  for (int k = 0; k < steps; ++k) {
    const double t = k * kDt;
    const double r = b_dt * (std::sin(kW * t) + 0.25 * std::sin(kW * t - kPi / 3.0));
    const double rp = b_dt * std::sin(kW * t - kPi / 4.0);
    double e = 0.1 * r + noise * rng.normal();
    if (truth == Truth::stuck) e -= r;
    if (truth == Truth::partner_stuck) e -= rp;
    o = ev.step({0, e, r, true, rp});
  }
  return o;
}

}  // namespace

TEST_CASE("Lock-in: parameters are validated") {
  sf::LockInHealthEvaluator::Params p;
  p.omega_radps = 2.0 * kPi * 3.0;  // 16.7 steps per period at 50 Hz
  CHECK_THROWS_AS(sf::LockInHealthEvaluator(p), std::invalid_argument);
  p = {};
  p.min_blocks = 1;
  CHECK_THROWS_AS(sf::LockInHealthEvaluator(p), std::invalid_argument);
  p = {};
  p.max_blocks = 3;
  CHECK_THROWS_AS(sf::LockInHealthEvaluator(p), std::invalid_argument);
  p = {};
  p.failed_fraction = 1.0;
  CHECK_THROWS_AS(sf::LockInHealthEvaluator(p), std::invalid_argument);
  p = {};
  CHECK(sf::LockInHealthEvaluator(p).period_steps() == 50);  // Remark 2: 1 Hz at 50 Hz
}

SCENARIO("Lock-in on synthetic signals with broadband noise") {
  // The excitation's share per step is about 0.02 rad/s; white noise of the same rms.
  const double noise = 0.02;
  GIVEN("a stuck surface") {
    const auto o = run(Truth::stuck, noise, 500);
    THEN("about all of its modelled moment is missing, and it is declared failed") {
      CHECK(o.missing_fraction == Approx(0.9).margin(0.15));  // 1 - the 10 % model error
      CHECK(o.verdict == Verdict::failed);
    }
  }
  GIVEN("a healthy surface") {
    const auto o = run(Truth::healthy, noise, 500);
    THEN("nothing is missing and it passes") {
      CHECK(o.missing_fraction == Approx(-0.1).margin(0.15));
      CHECK(o.verdict == Verdict::healthy);
    }
  }
  GIVEN("a healthy surface whose partner is stuck") {
    const auto o = run(Truth::partner_stuck, noise, 500);
    THEN("the partner's missing share is not taken for the tested surface's") {
      CHECK(o.missing_fraction == Approx(-0.1).margin(0.2));
      CHECK(o.partner_missing_fraction > 0.5);
      CHECK(o.verdict == Verdict::healthy);
    }
    THEN("without the partner regressor it would look failed") {
      // The same signals with has_partner false: e ~ -r_p projects onto r.
      sf::LockInHealthEvaluator::Params p;
      p.omega_radps = kW;
      sf::LockInHealthEvaluator ev(p);
      fdisim::numerics::RandomStream rng(7);
      sf::LockInHealthEvaluator::Output o1;
      for (int k = 0; k < 500; ++k) {
        const double t = k * kDt;
        const double r = 0.02 * (std::sin(kW * t) + 0.25 * std::sin(kW * t - kPi / 3.0));
        const double rp = 0.02 * std::sin(kW * t - kPi / 4.0);
        o1 = ev.step({0, 0.1 * r - rp + noise * rng.normal(), r, false, 0.0});
      }
      CHECK(o1.missing_fraction > 0.3);
      CHECK(o1.missing_fraction > o.missing_fraction + 0.3);
    }
  }
  GIVEN("noise far above the excitation's share") {
    int wrong = 0;
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      if (run(Truth::healthy, 1.0, 500, {}, seed).verdict == Verdict::failed) ++wrong;
      if (run(Truth::stuck, 1.0, 500, {}, seed).verdict == Verdict::healthy) ++wrong;
    }
    THEN("it mostly stays undecided rather than decide wrong") { CHECK(wrong <= 2); }
  }
  GIVEN("more blocks") {
    sf::LockInHealthEvaluator::Params p;
    p.max_blocks = 40;
    const auto few = run(Truth::stuck, noise, 25 + 8 * 20, p);
    const auto many = run(Truth::stuck, noise, 25 + 32 * 20, p);
    THEN("the spread shrinks about as 1/sqrt(M)") {
      CHECK(few.blocks == 8);
      CHECK(many.blocks == 32);
      CHECK(many.sigma < 0.75 * few.sigma);
      CHECK(many.sigma > 0.25 * few.sigma);
    }
  }
}

TEST_CASE("Lock-in: blocks, settling and restarts") {
  sf::LockInHealthEvaluator::Params p;
  sf::LockInHealthEvaluator ev(p);  // 1 Hz at 50 Hz: 50 steps per block, 25 settling steps
  sf::LockInHealthEvaluator::Output o;
  for (int k = 0; k < 25 + 49; ++k) o = ev.step({2, 0.0, std::sin(2.0 * kPi * k * kDt), true, 0.0});
  CHECK(o.blocks == 0);
  o = ev.step({2, 0.0, 1.0, true, 0.0});
  CHECK(o.blocks == 1);
  CHECK(o.verdict == Verdict::undecided);  // fewer than min_blocks
  o = ev.step({3, 0.0, 1.0, true, 0.0});   // another surface: a new test
  CHECK(o.blocks == 0);
  CHECK(o.surface == 3);
  o = ev.step({-1, 0.0, 0.0, false, 0.0});
  CHECK(o.surface == -1);
  CHECK(o.verdict == Verdict::undecided);
}

TEST_CASE("Lock-in: its input from the model (Eq. 1)") {
  const auto params = sf::smac_fdi_params(fdisim::testing::smac_aircraft());
  const sf::TurnRateModel model(params.residual.model);
  const Eigen::Vector3d w0(0.01, -0.02, 0.03), w1(0.02, -0.01, 0.01);
  const sf::AirInput air{30.0, 0.05, 0.01};
  fdisim::model::SurfaceVector u(5);
  u << 0.02, -0.01, 0.03, 0.03, 0.01;
  const auto li = sf::lock_in_sample(model, 0.02, 0, 0, {1}, w0, air, u, w1);
  const Eigen::Vector3d f = model.omega_dot(w0, air, u);
  fdisim::model::SurfaceVector u0 = u, up = u;
  u0[0] = 0.0;
  up[1] = 0.0;
  CHECK(li.response == Approx(w1.x() - w0.x() - 0.02 * f.x()));
  CHECK(li.regressor == Approx(0.02 * (f.x() - model.omega_dot(w0, air, u0).x())));
  CHECK(li.has_partner);
  CHECK(li.partner_regressor == Approx(0.02 * (f.x() - model.omega_dot(w0, air, up).x())));
  // An aileron's share of the roll acceleration has its effectiveness' sign (C_La1 < 0).
  CHECK(li.regressor < 0.0);
}
