// SPDX-License-Identifier: MIT
// The autopilot flying the real plant (AircraftPlant + SensorSuite, no middleware) at 200 Hz
// from straight-and-level trim at 30 m/s, 100 m, with the sensor noise of SMAC-FDI Table 1.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "closed_loop_harness.h"
#include "numerics/units.h"

namespace {

using fdisim::testing::ClosedLoop;
using fdisim::testing::ClosedLoopSetup;
using fdisim::testing::FlightEnvelope;
using fdisim::testing::fly;

using fdisim::numerics::kDegToRad;
constexpr std::int64_t kStepsPerSecond = 200;

void report(const std::string& what, const FlightEnvelope& e) {
  INFO(what << ": max |altitude error| " << e.max_altitude_error_m << " m, max |airspeed error| "
            << e.max_airspeed_error_mps << " m/s, max |bank| " << e.max_bank_rad / kDegToRad
            << " deg");
  CHECK_FALSE(e.departed);
  CHECK(e.max_altitude_error_m < 3.0);
  CHECK(e.max_airspeed_error_mps < 1.0);
  CHECK(e.max_bank_rad < 5.0 * kDegToRad);
}

}  // namespace

SCENARIO("The autopilot holds altitude, airspeed and heading for 300 s with sensor noise",
         "[autopilot][closed-loop]") {
  GIVEN("the healthy SMAC-FDI aircraft trimmed at 30 m/s, 100 m, noise of Table 1 on") {
    ClosedLoopSetup setup;
    ClosedLoop loop(setup);
    WHEN("it flies 300 s") {
      const FlightEnvelope e = fly(loop, 300 * kStepsPerSecond, 20 * kStepsPerSecond, 30.0, 100.0);
      THEN("after a 20 s transient it stays within 3 m and 1 m/s, wings level") {
        report("healthy", e);
        CHECK(std::abs(loop.truth().euler_rad.z()) < 2.0 * kDegToRad);
      }
    }
  }
}

SCENARIO("The autopilot keeps flying with any one surface stuck", "[autopilot][closed-loop]") {
  const char* names[] = {"aileron1", "aileron2", "elevator1", "elevator2", "rudder"};
  const double angle_deg = GENERATE(2.0, -1.0);
  const int surface = GENERATE(0, 1, 2, 3, 4);
  GIVEN(std::string(names[surface]) + " stuck at " + std::to_string(angle_deg) +
        " deg from 10 s on") {
    ClosedLoopSetup setup;
    setup.faults.push_back({surface, angle_deg * kDegToRad, 10 * kStepsPerSecond, INT64_MAX});
    ClosedLoop loop(setup);
    WHEN("it flies 90 s") {
      const FlightEnvelope transient =
          fly(loop, 30 * kStepsPerSecond, 10 * kStepsPerSecond, 30.0, 100.0);
      const FlightEnvelope settled = fly(loop, 60 * kStepsPerSecond, 0, 30.0, 100.0);
      THEN("the fault transient stays small, and 20 s after the fault the bounds hold again") {
        INFO("transient: max |altitude error| " << transient.max_altitude_error_m
                                                << " m, max |bank| "
                                                << transient.max_bank_rad / kDegToRad << " deg");
        CHECK_FALSE(transient.departed);
        CHECK(transient.max_bank_rad < 10.0 * kDegToRad);
        CHECK(transient.max_altitude_error_m < 5.0);
        report(names[surface], settled);
      }
    }
  }
}
