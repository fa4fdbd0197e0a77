// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include "diagnosis/smac_fdi/fault_isolator.h"

using fdisim::diagnosis::smac_fdi::FaultIsolator;
using Mode = FaultIsolator::Mode;

namespace {

// The SMAC-FDI surfaces: aileron1, aileron2 (roll), elevator1, elevator2 (pitch), rudder (yaw).
FaultIsolator::Params params() {
  FaultIsolator::Params p;
  p.surfaces = {{0, 0.01}, {0, 0.01}, {1, 0.01}, {1, 0.01}, {2, 0.01}};
  p.settle_s = 0.2;
  p.confirm_s = 0.1;
  p.test_s = 1.0;
  p.abort_s = 0.4;
  p.clear_s = 0.2;
  return p;
}

FaultIsolator::Input input(bool detected, Eigen::Vector3d lp1, int high_lambda = -1) {
  FaultIsolator::Input in;
  in.fault_detected = detected;
  in.lp1_residual_radps = lp1;
  in.lambda_rad = fdisim::model::SurfaceVector::Constant(5, 0.002);
  if (high_lambda >= 0) in.lambda_rad[high_lambda] = 0.02;
  return in;
}

}  // namespace

SCENARIO("The isolator's state machine (Sec. 3.5)") {
  FaultIsolator iso(params());
  GIVEN("no fault") {
    for (int i = 0; i < 10; ++i)
      CHECK(iso.step(input(false, Eigen::Vector3d::Zero())).mode == Mode::idle);
  }
  GIVEN("a fault is detected with a large q~ residual") {
    const Eigen::Vector3d lp1(0.01, 0.3, 0.0);  // q~ over its 0.2 threshold, p~ under 0.03
    auto o = iso.step(input(true, lp1));
    THEN("the elevator group is tested first, then the others") {
      CHECK(o.mode == Mode::testing);
      CHECK(o.surface_under_test == 2);
      CHECK(iso.test_order() == std::vector<int>{2, 3, 0, 1, 4});
    }
    WHEN("elevator1 answers (Lambda low) for the whole test") {
      for (int i = 1; i <= 50; ++i) o = iso.step(input(true, lp1));  // test_s = 50 steps
      THEN("it passes and elevator2 is tested") {
        CHECK(o.surface_under_test == 3);
        CHECK(o.isolated_surface == -1);
      }
      AND_WHEN("elevator2 does not answer (Lambda high)") {
        int declared_at = -1;
        for (int i = 0; i < 30; ++i) {
          o = iso.step(input(true, lp1, 3));
          if (o.declared_now) declared_at = i;
        }
        THEN("it is declared after settle + confirm, and stays excited") {
          CHECK(declared_at == 10 + 5 - 1);  // settle 10 steps, then 5 above
          CHECK(o.mode == Mode::declared);
          CHECK(o.isolated_surface == 3);
          CHECK(o.surface_under_test == 3);
        }
        AND_WHEN("the fault disappears (ThereIsaFault low, Lambda low)") {
          int cleared_at = -1;
          for (int i = 0; i < 20; ++i) {
            o = iso.step(input(false, Eigen::Vector3d::Zero()));
            if (o.cleared_now) cleared_at = i;
          }
          THEN("it is cleared after clear_s") {
            CHECK(cleared_at == 9);
            CHECK(o.mode == Mode::idle);
            CHECK(o.isolated_surface == -1);
            CHECK(o.surface_under_test == -1);
          }
        }
        AND_WHEN("the surface answers again while the residuals are still high") {
          for (int i = 0; i < 10; ++i) o = iso.step(input(true, lp1));
          THEN("Lambda below half the threshold clears it") { CHECK(o.isolated_surface == -1); }
        }
      }
    }
    WHEN("the detection drops during the search") {
      for (int i = 0; i < 19; ++i) o = iso.step(input(false, lp1));
      CHECK(o.mode == Mode::testing);
      o = iso.step(input(false, lp1));
      THEN("the search ends after abort_s without a verdict") {
        CHECK(o.mode == Mode::idle);
        CHECK(o.isolated_surface == -1);
      }
    }
    WHEN("Lambda is high before the settle time only") {
      for (int i = 0; i < 10; ++i) o = iso.step(input(true, lp1, 2));
      for (int i = 0; i < 40; ++i) o = iso.step(input(true, lp1));
      THEN("no verdict is taken from the transient") { CHECK(o.isolated_surface == -1); }
    }
  }
  GIVEN("no surface fails its test") {
    auto o = iso.step(input(true, Eigen::Vector3d(0.05, 0.0, 0.0)));
    CHECK(o.surface_under_test == 0);
    for (int i = 0; i < 5 * 50; ++i) o = iso.step(input(true, Eigen::Vector3d(0.05, 0.0, 0.0)));
    THEN("the systematic test starts over") {
      CHECK(o.mode == Mode::testing);
      CHECK(o.surface_under_test == 0);
      CHECK(iso.test_position() == 0);
    }
  }
}

SCENARIO("Isolator parameters are validated") {
  auto p = params();
  p.test_s = 0.1;
  CHECK_THROWS_WITH(FaultIsolator(p), Catch::Contains("test_s"));
  p = params();
  p.surfaces[4].axis = 3;
  CHECK_THROWS_WITH(FaultIsolator(p), Catch::Contains("axis"));
}

SCENARIO("The isolator on the lock-in verdict (use_verdict)") {
  using Verdict = fdisim::diagnosis::smac_fdi::LockInHealthEvaluator::Verdict;
  FaultIsolator::Params p = params();
  p.use_verdict = true;
  p.verdict_test_s = 2.0;  // 100 steps
  FaultIsolator iso(p);
  const Eigen::Vector3d lp1(0.05, 0.0, 0.0);  // the aileron group first
  auto with = [&](Verdict v, bool detected = true) {
    FaultIsolator::Input in = input(detected, lp1, 0);  // Lambda high: must not matter
    in.verdict = v;
    return iso.step(in);
  };
  auto o = with(Verdict::undecided);
  REQUIRE(o.surface_under_test == 0);
  WHEN("the verdict stays undecided") {
    for (int i = 0; i < 99; ++i) o = with(Verdict::undecided);
    THEN("the surface is not declared, Lambda notwithstanding, and passes after verdict_test_s") {
      CHECK(o.mode == Mode::testing);
      CHECK(o.surface_under_test == 0);
      o = with(Verdict::undecided);
      CHECK(o.surface_under_test == 1);
    }
  }
  WHEN("the verdict is healthy") {
    o = with(Verdict::healthy);
    THEN("the next surface is tested at once") { CHECK(o.surface_under_test == 1); }
  }
  WHEN("the verdict is failed") {
    o = with(Verdict::failed);
    THEN("it is declared at once") {
      CHECK(o.declared_now);
      CHECK(o.isolated_surface == 0);
    }
    AND_WHEN("a healthy verdict holds for clear_s while the alarm stays on") {
      for (int i = 0; i < 9; ++i) CHECK(with(Verdict::healthy).isolated_surface == 0);
      o = with(Verdict::healthy);
      THEN("it is cleared") {
        CHECK(o.cleared_now);
        CHECK(o.mode == Mode::idle);
      }
    }
  }
  WHEN("the alarm goes quiet for abort_s") {
    for (int i = 0; i < 19; ++i) o = with(Verdict::undecided, false);
    THEN("the search ends") {
      CHECK(o.mode == Mode::testing);
      CHECK(with(Verdict::undecided, false).mode == Mode::idle);
    }
  }
}

SCENARIO("declare_needs_alarm (experimental): no declaration while ThereIsaFault is low") {
  using Verdict = fdisim::diagnosis::smac_fdi::LockInHealthEvaluator::Verdict;
  const Eigen::Vector3d lp1(0.05, 0.0, 0.0);  // the aileron group first
  GIVEN("the lock-in verdict (use_verdict)") {
    FaultIsolator::Params p = params();
    p.use_verdict = true;
    p.verdict_test_s = 2.0;  // 100 steps
    p.abort_s = 4.0;         // 200 steps: the search outlives the alarm's drop
    p.experimental.declare_needs_alarm = true;
    FaultIsolator iso(p);
    auto with = [&](Verdict v, bool detected) {
      FaultIsolator::Input in = input(detected, lp1);
      in.verdict = v;
      return iso.step(in);
    };
    auto o = with(Verdict::undecided, true);
    REQUIRE(o.surface_under_test == 0);
    WHEN("the verdict turns failed after the alarm has dropped") {
      for (int i = 0; i < 20; ++i) o = with(Verdict::undecided, false);
      for (int i = 0; i < 30; ++i) {
        o = with(Verdict::failed, false);
        CHECK_FALSE(o.declared_now);
      }
      THEN("the surface stays under test, not isolated") {
        CHECK(o.mode == Mode::testing);
        CHECK(o.surface_under_test == 0);
        CHECK(o.isolated_surface == -1);
      }
      AND_WHEN("the alarm returns and the verdict still says failed") {
        o = with(Verdict::failed, true);
        THEN("it is declared at that step") {
          CHECK(o.declared_now);
          CHECK(o.isolated_surface == 0);
        }
      }
      AND_WHEN("the alarm stays low") {
        for (int i = 0; i < 50; ++i) o = with(Verdict::failed, false);
        THEN("the test ends after verdict_test_s undeclared and the next surface is tested") {
          CHECK(o.surface_under_test == 1);
          CHECK(o.isolated_surface == -1);
        }
      }
    }
    WHEN("the verdict is failed while the alarm is high") {
      o = with(Verdict::failed, true);
      THEN("it is declared at once, as without the option") { CHECK(o.declared_now); }
    }
  }
  GIVEN("Lambda (the paper's AHE)") {
    FaultIsolator::Params p = params();
    p.abort_s = 4.0;
    p.experimental.declare_needs_alarm = true;
    FaultIsolator iso(p);
    iso.step(input(true, lp1));
    FaultIsolator::Output o;
    for (int i = 0; i < 30; ++i) {  // Lambda of aileron1 high past settle + confirm (15 steps)
      o = iso.step(input(false, lp1, 0));
      CHECK_FALSE(o.declared_now);
    }
    o = iso.step(input(true, lp1, 0));
    THEN("the confirmed Lambda declares only when the alarm is back") {
      CHECK(o.declared_now);
      CHECK(o.isolated_surface == 0);
    }
  }
}

SCENARIO("A surface's own test_s (option): the rudder tested longer than the others") {
  FaultIsolator::Params p = params();
  p.surfaces[4].test_s = 2.0;  // 100 steps; the others 1.0 s (50)
  FaultIsolator iso(p);
  const Eigen::Vector3d lp1(0.0, 0.0, 0.6);  // r~ over its 0.5 threshold: the rudder first
  auto o = iso.step(input(true, lp1));
  CHECK(o.surface_under_test == 4);
  for (int i = 1; i <= 99; ++i) o = iso.step(input(true, lp1));
  CHECK(o.surface_under_test == 4);  // a 1 s test would have passed it at step 50
  o = iso.step(input(true, lp1));
  CHECK(o.surface_under_test == 0);  // passed; then the roll group (ties keep roll, pitch)
  CHECK(o.isolated_surface == -1);
  for (int i = 1; i <= 49; ++i) o = iso.step(input(true, lp1));
  CHECK(o.surface_under_test == 0);
  o = iso.step(input(true, lp1));
  CHECK(o.surface_under_test == 1);  // aileron1 took the default 1 s
  p.surfaces[4].test_s = 0.1;        // shorter than settle_s 0.2
  CHECK_THROWS_AS(FaultIsolator(p), std::invalid_argument);
}

namespace {

// use_response: 1.0 s tests (50 steps), settle 0.2 s; estimates are the test's inputs.
FaultIsolator::Params response_params() {
  FaultIsolator::Params p = params();
  p.use_response = true;
  p.response_test_s = 1.0;
  p.response_ratio = 0.4;
  p.response_boundary = 1.0;
  p.response_confidence = 1.0;
  p.response_single_boundary = 1.0;
  p.response_clear_quiet_s = 2.0;
  return p;
}

// The short window's estimate of the surface under test: rho per surface, se 0.05.
FaultIsolator::Input response_input(bool detected, const Eigen::Vector3d& lp1, int under_test,
                                    const std::vector<double>& rho, int high_lambda = -1) {
  FaultIsolator::Input in = input(detected, lp1, high_lambda);
  if (under_test >= 0) {
    const double r = rho[static_cast<std::size_t>(under_test)];
    in.response.test = {r, 0.05, 50};
    in.response.recovery = {r, 0.05, 50};
  }
  return in;
}

// Steps until a declaration (or `steps`), feeding each step the estimate of the surface the
// isolator is testing; returns the declared surface, -1 none.
int run(FaultIsolator& iso, const Eigen::Vector3d& lp1, const std::vector<double>& rho, int steps,
        int high_lambda = -1) {
  int under_test = -1;
  for (int i = 0; i < steps; ++i) {
    const auto o = iso.step(response_input(true, lp1, under_test, rho, high_lambda));
    if (o.declared_now) return o.isolated_surface;
    under_test = o.surface_under_test;
  }
  return -1;
}

}  // namespace

SCENARIO("The response test compares the partners of a group (ours, issue 20)") {
  const Eigen::Vector3d roll(0.1, 0.0, 0.0);  // p~ points at the ailerons
  GIVEN("aileron2 stuck (no answer) and aileron1 answering more than usual (its partner stuck)") {
    FaultIsolator iso(response_params());
    const int declared = run(iso, roll, {1.6, 0.1, 1.0, 1.0, 1.5}, 200);
    THEN("aileron1 is tested first and passes; aileron2 is declared at the end of its test") {
      CHECK(declared == 1);
      CHECK(iso.mode() == Mode::declared);
    }
  }
  GIVEN("aileron1 stuck: it is tested first, and declared only once aileron2 has answered") {
    FaultIsolator iso(response_params());
    std::vector<double> rho{0.1, 1.6, 1.0, 1.0, 1.5};
    int under_test = -1, declared = -1, at = -1;
    for (int i = 0; i < 200 && declared < 0; ++i) {
      const auto o = iso.step(response_input(true, roll, under_test, rho));
      if (o.declared_now) declared = o.isolated_surface, at = i;
      under_test = o.surface_under_test;
    }
    CHECK(declared == 0);
    CHECK(at >= 100);  // after both 1 s tests: the partner's health measured first
  }
  GIVEN("the weaker answer is not under response_ratio x the other's") {
    FaultIsolator iso(response_params());
    CHECK(run(iso, roll, {1.6, 0.8, 1.0, 1.0, 1.5}, 400) == -1);
  }
  GIVEN("both ailerons silent: no partner is healthy") {
    FaultIsolator iso(response_params());
    CHECK(run(iso, roll, {0.1, 0.1, 1.0, 1.0, 1.5}, 400) == -1);
  }
  GIVEN("a one-surface group (the rudder): Lambda high but the rudder answers") {
    FaultIsolator iso(response_params());
    const Eigen::Vector3d yaw(0.0, 0.0, 1.0);
    THEN("no declaration; with its answer low, it is declared") {
      CHECK(run(iso, yaw, {1.0, 1.0, 1.0, 1.0, 1.5}, 40, 4) == -1);
      FaultIsolator iso2(response_params());
      CHECK(run(iso2, yaw, {1.0, 1.0, 1.0, 1.0, 0.2}, 40, 4) == 4);
    }
  }
}

SCENARIO("A declared surface of a compared group holds until it answers again (ours)") {
  const Eigen::Vector3d roll(0.1, 0.0, 0.0);
  FaultIsolator iso(response_params());
  std::vector<double> rho{1.6, 0.1, 1.0, 1.0, 1.5};
  REQUIRE(run(iso, roll, rho, 200) == 1);
  WHEN("the alarm drops for less than response_clear_quiet_s while aileron2 stays silent") {
    for (int i = 0; i < 90; ++i) {
      CHECK(iso.step(response_input(false, roll, 1, rho)).isolated_surface == 1);
    }
    THEN("the verdict holds") { CHECK(iso.mode() == Mode::declared); }
  }
  WHEN("aileron2 answers again (over 0.4 x aileron1's 1.6) for clear_s") {
    rho[1] = 1.2;
    int cleared_at = -1;
    for (int i = 0; i < 30 && cleared_at < 0; ++i) {
      if (iso.step(response_input(true, roll, 1, rho)).cleared_now) cleared_at = i;
    }
    THEN("it is cleared after clear_s (10 steps)") { CHECK(cleared_at == 9); }
  }
  WHEN("the alarm stays low for response_clear_quiet_s") {
    int cleared_at = -1;
    for (int i = 0; i < 150 && cleared_at < 0; ++i) {
      if (iso.step(response_input(false, roll, 1, rho)).cleared_now) cleared_at = i;
    }
    THEN("it is cleared then (100 steps)") { CHECK(cleared_at == 99); }
  }
}
