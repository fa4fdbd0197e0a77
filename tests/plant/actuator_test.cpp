// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <cmath>

#include "plant/actuator.h"
#include "plant/aircraft_plant.h"
#include "plant_test_util.h"
#include "smac_aircraft.h"

using namespace fdisim::plant;
using namespace fdisim::model;
using namespace fdisim::numerics;
using fdisim::plant::test::kDegToRad;

SCENARIO("An actuator obeys its rate and position limits", "[plant][actuator]") {
  GIVEN("a SMAC servo: +-25 deg, 200 deg/s, 0.03 s lag, at 200 Hz") {
    const SurfaceParams s = test::smac_surface("elevator1", "elevator");
    const double dt = 0.005;
    const double max_step = s.rate_limit_radps * dt;
    Actuator actuator(s, dt, 0.0);

    WHEN("it is commanded far beyond +max, then far beyond -min") {
      double worst_step = 0.0, lowest = 0.0, highest = 0.0;
      double previous = actuator.position();
      for (int k = 0; k < 400; ++k) {
        const double position = actuator.step(k < 200 ? 3.0 : -3.0);
        worst_step = std::max(worst_step, std::abs(position - previous));
        lowest = std::min(lowest, position);
        highest = std::max(highest, position);
        previous = position;
      }
      THEN("no step exceeds rate * dt and the position never leaves its limits") {
        CHECK(worst_step <= max_step + 1e-12);
        CHECK(worst_step > 0.9 * max_step);  // the limit was actually reached
        CHECK(highest == s.max_rad);
        CHECK(lowest == s.min_rad);
        CHECK(actuator.position() == s.min_rad);
      }
    }

    WHEN("it gets a small step command that never hits the rate limit") {
      const double command = 2.0 * kDegToRad;
      REQUIRE((1.0 - std::exp(-dt / s.time_constant_s)) * command < max_step);
      int k = 0;
      double error_at_tau = 0.0;
      for (; k < 200; ++k) {
        actuator.step(command);
        if (k + 1 == 6) error_at_tau = command - actuator.position();  // t = 0.03 s = tau
      }
      THEN("it follows the exact first-order lag and converges to the command") {
        CHECK(error_at_tau == Approx(command * std::exp(-1.0)).epsilon(1e-12));
        CHECK(actuator.position() == Approx(command).epsilon(1e-12));
      }
    }

    WHEN("its position is forced outside the limits") {
      actuator.set_position(1.0);
      THEN("it is clamped") { CHECK(actuator.position() == s.max_rad); }
    }
  }
}

SCENARIO("The plant's throttle lags and stays in [0, 1]", "[plant][actuator]") {
  GIVEN("the trimmed SMAC plant") {
    const AircraftPlant::Params p = test::trimmed_smac_plant();
    AircraftPlant plant(p);
    AircraftPlant::Input in = test::hold_initial(p);
    WHEN("throttle 2 is commanded") {
      in.throttle_cmd = 2.0;
      const double first = plant.step(1, in).throttle;
      double last = first;
      for (std::int64_t k = 2; k <= 1000; ++k) last = plant.step(k, in).throttle;
      THEN("the first step is the exact lag toward 1 and it settles at 1, never above") {
        const double gain = 1.0 - std::exp(-0.005 / p.aircraft.thrust.time_constant_s);
        CHECK(first == Approx(p.initial_throttle + gain * (1.0 - p.initial_throttle)));
        CHECK(last <= 1.0);
        CHECK(last == Approx(1.0).epsilon(1e-9));
      }
    }
  }
}
