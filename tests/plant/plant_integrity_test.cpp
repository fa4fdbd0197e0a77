// SPDX-License-Identifier: MIT
// The plant's output checked each step: a trimmed flight passes, and each kind of broken state
// is named by its field.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "plant/plant_integrity.h"
#include "plant_test_util.h"

using Catch::Matchers::Contains;
using fdisim::plant::AircraftPlant;
using fdisim::plant::first_implausible_field;

SCENARIO("a trimmed flight's plant output is finite and plausible at every step") {
  const AircraftPlant::Params p = fdisim::plant::test::trimmed_smac_plant();
  AircraftPlant plant(p);
  const AircraftPlant::Input in = fdisim::plant::test::hold_initial(p);
  CHECK(first_implausible_field(plant.initial_output()).empty());
  for (int k = 1; k <= 2000; ++k) {
    const std::string why = first_implausible_field(plant.step(k, in));
    INFO("step " << k);
    REQUIRE(why.empty());
  }
}

SCENARIO("a broken plant output is named by its first bad field") {
  const AircraftPlant::Params p = fdisim::plant::test::trimmed_smac_plant();
  const AircraftPlant plant(p);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  {
    AircraftPlant::Output out = plant.initial_output();
    out.state.velocity_B_mps.y() = nan;
    CHECK_THAT(first_implausible_field(out), Contains("v_mps") && Contains("not finite"));
  }
  {
    AircraftPlant::Output out = plant.initial_output();
    out.state.omega_B_radps.z() = -80.0;
    CHECK_THAT(first_implausible_field(out), Contains("r_radps = -80"));
  }
  {
    AircraftPlant::Output out = plant.initial_output();
    out.state.velocity_B_mps.x() = 400.0;
    CHECK_THAT(first_implausible_field(out), Contains("speed of sound"));
  }
  {
    AircraftPlant::Output out = plant.initial_output();
    out.state.q_NB.coeffs() *= 1.01;
    CHECK_THAT(first_implausible_field(out), Contains("unit norm"));
  }
  {
    AircraftPlant::Output out = plant.initial_output();
    out.deflection_rad[2] = std::numeric_limits<double>::infinity();
    CHECK_THAT(first_implausible_field(out), Contains("deflection_rad[2]"));
  }
}
