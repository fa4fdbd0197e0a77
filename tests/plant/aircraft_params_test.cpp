// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <limits>

#include "plant/aircraft_plant.h"
#include "plant_test_util.h"
#include "smac_aircraft.h"

using namespace fdisim::plant;
using namespace fdisim::model;
using namespace fdisim::numerics;
using Catch::Contains;

SCENARIO("Aircraft parameters are validated with the field named", "[plant][validation]") {
  GIVEN("the SMAC parameters") {
    AircraftParams a = test::smac_aircraft();
    THEN("they are valid and surfaces can be found by name") {
      CHECK_NOTHROW(a.validate());
      CHECK(a.surface_index("elevator2") == 3);
      CHECK(a.surface_index("flap") == -1);
    }
    WHEN("the mass is negative") {
      a.mass_kg = -1.0;
      THEN("validate names the field and the value") {
        CHECK_THROWS_AS(a.validate(), std::invalid_argument);
        CHECK_THROWS_WITH(a.validate(), "aircraft.mass_kg must be > 0, found -1");
      }
    }
    WHEN("the mass is NaN") {
      a.mass_kg = std::numeric_limits<double>::quiet_NaN();
      THEN("it is rejected") { CHECK_THROWS_WITH(a.validate(), Contains("mass_kg")); }
    }
    WHEN("the inertia is not symmetric") {
      a.inertia_B_kgm2(2, 0) = 0.4;
      THEN("validate says so") {
        CHECK_THROWS_WITH(a.validate(),
                          Contains("inertia_B_kgm2") && Contains("symmetric") && Contains("0.4"));
      }
    }
    WHEN("the inertia is symmetric but indefinite") {
      a.inertia_B_kgm2(0, 2) = a.inertia_B_kgm2(2, 0) = 6.0;  // 2.56 * 11.3 < 36
      THEN("validate says it is not positive definite") {
        CHECK_THROWS_WITH(a.validate(),
                          Contains("inertia_B_kgm2") && Contains("positive definite"));
      }
    }
    WHEN("two surfaces share a name") {
      a.surfaces[3].name = "elevator1";
      THEN("the duplicate is named") {
        CHECK_THROWS_WITH(a.validate(), Contains("surfaces[3].name") && Contains("elevator1") &&
                                            Contains("unique"));
      }
    }
    WHEN("a surface has min >= max") {
      a.surfaces[4].min_rad = a.surfaces[4].max_rad;
      THEN("the surface and the field are named") {
        CHECK_THROWS_WITH(a.validate(), Contains("rudder") && Contains("min_rad"));
      }
    }
    WHEN("a surface has a non-positive rate limit or lag") {
      a.surfaces[0].rate_limit_radps = 0.0;
      THEN("it is named") {
        CHECK_THROWS_WITH(a.validate(), Contains("aileron1") && Contains("rate_limit_radps"));
      }
    }
    WHEN("the geometry or a coefficient is bad") {
      AircraftParams b = a;
      b.span_m = 0.0;
      AircraftParams c = a;
      c.Cm.q_hat = std::numeric_limits<double>::infinity();
      THEN("each is named") {
        CHECK_THROWS_WITH(b.validate(), Contains("span_m"));
        CHECK_THROWS_WITH(c.validate(), Contains("Cm.q_hat"));
      }
    }
    WHEN("there are no surfaces, or too many") {
      AircraftParams none = a;
      none.surfaces.clear();
      AircraftParams many = a;
      for (int i = 0; i < kMaxSurfaces; ++i) {
        many.surfaces.push_back(test::smac_surface("extra" + std::to_string(i), "aileron"));
      }
      THEN("both are refused") {
        CHECK_THROWS_WITH(none.validate(), Contains("surfaces"));
        CHECK_THROWS_WITH(many.validate(), Contains("surfaces") && Contains("at most 12"));
      }
    }
    WHEN("a model is built from bad parameters") {
      a.chord_m = -0.5;
      THEN("the constructor validates them") {
        CHECK_THROWS_WITH(AircraftModel(a), Contains("chord_m") && Contains("-0.5"));
      }
    }
  }
}

SCENARIO("Plant parameters are validated with the field named", "[plant][validation]") {
  GIVEN("valid trimmed SMAC plant parameters") {
    AircraftPlant::Params p = test::trimmed_smac_plant();
    REQUIRE_NOTHROW(AircraftPlant(p));
    THEN("a bad step, substep count, deflection size, throttle or fault is refused") {
      AircraftPlant::Params q = p;
      q.dt_ns = 0;
      CHECK_THROWS_WITH(AircraftPlant(q), Contains("dt_ns"));
      q = p;
      q.substeps = 0;
      CHECK_THROWS_WITH(AircraftPlant(q), Contains("substeps"));
      q = p;
      q.initial_deflection_rad.resize(4);
      CHECK_THROWS_WITH(AircraftPlant(q), Contains("initial_deflection_rad"));
      q = p;
      q.initial_throttle = 1.5;
      CHECK_THROWS_WITH(AircraftPlant(q), Contains("initial_throttle"));
      q = p;
      q.faults = {SurfaceFault{5, 0.0, 0, 10}};
      CHECK_THROWS_WITH(AircraftPlant(q), Contains("faults[0].surface"));
      q = p;
      q.faults = {SurfaceFault{1, 0.0, 10, 10}};
      CHECK_THROWS_WITH(AircraftPlant(q), Contains("faults[0].end_step"));
      q = p;
      q.aircraft.mass_kg = 0.0;
      CHECK_THROWS_WITH(AircraftPlant(q), Contains("mass_kg"));
    }
  }
}
