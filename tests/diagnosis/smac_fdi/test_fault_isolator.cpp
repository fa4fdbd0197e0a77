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
