// SPDX-License-Identifier: MIT
// The aircraft parameter file: the shipped SMAC-FDI aircraft and bad inputs (tests/config/bad).
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "config/config_error.h"
#include "config/scenario.h"
#include "numerics/units.h"

using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using fdisim::config::ConfigError;
using fdisim::config::load_aircraft;
using fdisim::model::AircraftParams;

namespace {

const std::string kSource = FDISIM_SOURCE_DIR;
const std::string kAircraft = kSource + "/deploy/aircraft/smac-fdi.yaml";
std::string bad(const std::string& name) { return kSource + "/tests/config/bad/" + name; }

ConfigError aircraft_error(const std::string& path) {
  try {
    (void)load_aircraft(path);
  } catch (const ConfigError& e) {
    return e;
  }
  FAIL("no ConfigError for " << path);
  throw std::logic_error("unreachable");
}

using fdisim::numerics::kDegToRad;

}  // namespace

SCENARIO("The shipped SMAC-FDI aircraft file loads with the values of Table A1") {
  const AircraftParams a = load_aircraft(kAircraft);
  CHECK(a.name == "smac-fdi");
  CHECK(a.mass_kg == 25.0);
  CHECK(a.inertia_B_kgm2(0, 0) == 2.56);
  CHECK(a.inertia_B_kgm2(1, 1) == 10.9);
  CHECK(a.inertia_B_kgm2(2, 2) == 11.3);
  CHECK(a.inertia_B_kgm2(0, 2) == 0.5);  // Ixz
  CHECK(a.inertia_B_kgm2(2, 0) == 0.5);
  CHECK(a.wing_area_m2 == 1.80);
  CHECK(a.span_m == 3.1);
  CHECK(a.chord_m == 0.58);
  CHECK(a.force_axes == fdisim::model::ForceAxes::body);
  CHECK(a.CX.constant == -2.12e-2);
  CHECK(a.CZ.alpha == -3.25);
  CHECK(a.Cm.q_hat == -9.83);
  CHECK(a.Cn.beta == 8.67e-2);
  CHECK(a.Cl.alpha == 0.0);  // a term left out is zero
  CHECK(a.thrust.max_thrust_N == 100.0);

  REQUIRE(a.surfaces.size() == 5);
  CHECK(a.surfaces[0].name == "aileron1");
  CHECK(a.surfaces[2].group == "elevator");
  CHECK(a.surfaces[0].dCl == -3.395e-2);
  CHECK(a.surfaces[4].name == "rudder");
  CHECK(a.surfaces[4].dCn == 0.0534);
  for (const auto& s : a.surfaces) {  // every surface inherits actuator_defaults
    CHECK(s.min_rad == -25.0 * kDegToRad);
    CHECK(s.max_rad == 25.0 * kDegToRad);
    CHECK(s.rate_limit_radps == 200.0 * kDegToRad);
    CHECK(s.time_constant_s == 0.03);
  }
}

TEST_CASE("A missing aircraft file is named with the reason") {
  const ConfigError e = aircraft_error(bad("no-such-aircraft.yaml"));
  CHECK(std::string(e.what()) ==
        bad("no-such-aircraft.yaml") + ": cannot open file: No such file or directory");
  CHECK(e.line() == 0);
}

TEST_CASE("Bad aircraft files are reported at the offending key") {
  SECTION("an unknown coefficient term") {
    const ConfigError e = aircraft_error(bad("unknown_term.yaml"));
    CHECK(e.line() == 14);
    CHECK(e.key() == "coefficients.Cm.alfa");
    CHECK_THAT(e.what(), StartsWith(bad("unknown_term.yaml") + ":14:8: coefficients.Cm.alfa: "
                                                               "unknown term 'alfa', did you "
                                                               "mean 'alpha'?"));
    CHECK_THAT(e.what(), Contains("known terms: constant, alpha, alpha2"));
  }
  SECTION("an inertia that is not symmetric") {
    const ConfigError e = aircraft_error(bad("asymmetric_inertia.yaml"));
    CHECK(e.line() == 8);
    CHECK(e.column() == 6);
    CHECK(e.key() == "inertia_kgm2[2][0]");
    CHECK_THAT(e.what(), Contains("the inertia must be symmetric, but this is 0.2 and [0][2] "
                                  "is 0.1"));
  }
  SECTION("an inertia that is not positive definite (AircraftParams::validate)") {
    const ConfigError e = aircraft_error(bad("not_positive_definite.yaml"));
    CHECK(e.line() == 5);
    CHECK(e.key() == "inertia_kgm2");
    CHECK_THAT(e.what(), StartsWith(bad("not_positive_definite.yaml") + ":5:"));
    CHECK_THAT(e.what(), Contains("positive definite"));
  }
  SECTION("an unknown surface group") {
    const ConfigError e = aircraft_error(bad("unknown_group.yaml"));
    CHECK(e.line() == 20);
    CHECK(e.key() == "surfaces[1].group");
    CHECK_THAT(e.what(), Contains("expected one of: aileron, elevator, rudder, found 'flap'"));
  }
  SECTION("actuator limits the wrong way round") {
    const ConfigError e = aircraft_error(bad("limits_reversed.yaml"));
    CHECK(e.line() == 17);
    CHECK(e.key() == "actuator_defaults.max_deg");
    CHECK_THAT(e.what(), Contains("max_deg (-20) must be greater than min_deg (20)"));
  }
  SECTION("a YAML merge key") {
    const ConfigError e = aircraft_error(bad("merge_key.yaml"));
    CHECK(e.line() == 21);
    CHECK(e.key() == "surfaces[0].<<");
    CHECK_THAT(e.what(), Contains("YAML merge keys are not supported"));
  }
}
