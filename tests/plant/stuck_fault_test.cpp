// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <cmath>

#include "plant/aircraft_plant.h"
#include "plant_test_util.h"
#include "smac_aircraft.h"

using namespace fdisim::plant;
using fdisim::plant::test::kDeg;

SCENARIO("A stuck surface stays put for its fault window, then follows again", "[plant][fault]") {
  GIVEN("the trimmed SMAC plant with elevator1 stuck at +5 deg over steps [100, 300)") {
    AircraftPlant::Params p = test::trimmed_smac_plant();
    StuckSurfaceFault fault;
    fault.surface = 2;
    fault.angle_rad = 5.0 * kDeg;
    fault.start_step = 100;
    fault.end_step = 300;
    p.faults = {fault};
    AircraftPlant plant(p);
    const double max_step = p.aircraft.surfaces[2].rate_limit_radps * 0.005;

    WHEN("both elevators are commanded to a sine of +-10 deg, then -8 deg from step 300") {
      bool stuck_in_window = true, free_outside = true, mask_right = true, other_followed = true;
      double worst_step_after = 0.0;
      double previous = plant.initial_output().deflection_rad[2];
      double last = 0.0;
      for (std::int64_t k = 1; k <= 500; ++k) {
        AircraftPlant::Input in = test::hold_initial(p);
        const double command =
            k <= 300
                ? 10.0 * kDeg * std::sin(2.0 * test::kPi * 0.5 * static_cast<double>(k) * 0.005)
                : -8.0 * kDeg;
        in.command_rad[2] = in.command_rad[3] = command;
        const AircraftPlant::Output& out = plant.step(k, in);
        const bool active = k >= 100 && k < 300;
        const double d = out.deflection_rad[2];
        if (active && d != fault.angle_rad) stuck_in_window = false;
        if (!active && d == fault.angle_rad) free_outside = false;
        if (out.stuck_mask != (active ? (1u << 2) : 0u)) mask_right = false;
        if (k >= 300) worst_step_after = std::max(worst_step_after, std::abs(d - previous));
        if (out.deflection_rad[3] == fault.angle_rad) other_followed = false;
        previous = d;
        last = d;
      }
      THEN("it sits exactly at the stuck angle inside the window and only there") {
        CHECK(stuck_in_window);
        CHECK(free_outside);
        CHECK(mask_right);
        CHECK(other_followed);
      }
      THEN("after the window it moves toward its command, rate limited, and reaches it") {
        CHECK(worst_step_after <= max_step + 1e-12);
        CHECK(worst_step_after > 0.9 * max_step);  // leaving 5 deg for -8 deg hits the rate limit
        CHECK(last == Approx(-8.0 * kDeg).epsilon(1e-9));
      }
    }
  }

  GIVEN("a fault from step 0 at an angle beyond the surface's limit") {
    AircraftPlant::Params p = test::trimmed_smac_plant();
    StuckSurfaceFault fault;
    fault.surface = 4;
    fault.angle_rad = 40.0 * kDeg;
    p.faults = {fault};
    AircraftPlant plant(p);
    THEN("the surface is stuck at its limit from the initial output on, for good") {
      CHECK(plant.initial_output().deflection_rad[4] == p.aircraft.surfaces[4].max_rad);
      CHECK(plant.initial_output().stuck_mask == (1u << 4));
      AircraftPlant::Input in = test::hold_initial(p);
      in.command_rad[4] = -0.2;
      for (std::int64_t k = 1; k <= 50; ++k) {
        REQUIRE(plant.step(k, in).deflection_rad[4] == p.aircraft.surfaces[4].max_rad);
      }
    }
  }
}

SCENARIO("The plant steps one base step at a time", "[plant]") {
  GIVEN("a plant at step 0") {
    const AircraftPlant::Params p = test::trimmed_smac_plant();
    AircraftPlant plant(p);
    const AircraftPlant::Input in = test::hold_initial(p);
    THEN("skipping or repeating a step is refused") {
      CHECK_THROWS_AS(plant.step(2, in), std::logic_error);
      CHECK(plant.step(1, in).step == 1);
      CHECK_THROWS_AS(plant.step(1, in), std::logic_error);
    }
    THEN("two plants given the same inputs produce bit-identical outputs") {
      AircraftPlant other(p);
      AircraftPlant::Input wiggle = in;
      bool identical = true;
      for (std::int64_t k = 1; k <= 200; ++k) {
        wiggle.command_rad[0] = 0.1 * std::sin(0.05 * static_cast<double>(k));
        const RigidBodyState a = plant.step(k, wiggle).state;
        const RigidBodyState b = other.step(k, wiggle).state;
        identical = identical && test::stacked(a) == test::stacked(b);
      }
      CHECK(identical);
    }
  }
}
