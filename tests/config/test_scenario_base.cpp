// SPDX-License-Identifier: MIT
// `base: FILE` in a scenario (config/scenario_base.h): the merge, chains, loops,
// where errors point, and relative paths taken from the file that wrote them. Fixtures:
// tests/config/base/ (their line numbers are part of the tests).
#include <catch2/catch.hpp>

#include "tests/support/scenario_error.h"

#include <filesystem>
#include <string>

#include "config/config_error.h"
#include "config/diagnoser_kinds.h"
#include "config/scenario.h"
#include "model/aircraft_model.h"
#include "model/trim.h"

using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using fdisim::config::ConfigError;
using fdisim::config::load_scenario;
using fdisim::config::Scenario;
using fdisim::config::to_yaml;

namespace {

const std::string kSource = FDISIM_SOURCE_DIR;
std::string fixture(const std::string& name) { return kSource + "/tests/config/base/" + name; }

ConfigError error_of(const std::string& path) { return fdisim::testing::scenario_error(path); }

// The error is at file:line, about key, and says message_part.
void check_error_at(const ConfigError& e, const std::string& file, int line, const std::string& key,
                    const std::string& message_part) {
  INFO(e.what());
  CHECK(e.file() == file);
  CHECK(e.line() == line);
  CHECK(e.key() == key);
  CHECK_THAT(e.what(), StartsWith(file + ":" + std::to_string(line) + ":"));
  CHECK_THAT(e.message(), Contains(message_part));
}

}  // namespace

SCENARIO("a scenario on a base takes the base's keys and replaces the ones it sets", "[base]") {
  GIVEN("variant.yaml on flight.yaml") {
    const Scenario s = load_scenario(fixture("variant.yaml"));
    THEN("scalars it sets replace the base's, the others are the base's") {
      CHECK(s.name == "variant");
      CHECK(s.seed == 4);
      CHECK(s.duration_ns == 60'000'000'000);
      CHECK(s.trim.airspeed_mps == 30.0);
    }
    THEN("maps merge key by key, at every depth") {
      CHECK(s.sensors.noise);                     // components.sensors.noise: the base's
      CHECK(s.sensors.sigma.gyro_radps == 0.01);  // components.sensors.sigma: the base's key
      CHECK(s.sensors.sigma.accel_mps2 == 0.2);   // ... and this file's
      CHECK(s.autopilot.enabled);                 // components.autopilot: the base's
      CHECK(s.recorder.rate_divider == 4);
    }
    THEN("a list is replaced whole") {
      REQUIRE(s.faults.size() == 1);
      CHECK(s.faults[0].surface == "aileron1");
    }
    THEN("it resolves to the same scenario as the file written out without a base") {
      CHECK(to_yaml(s) == to_yaml(load_scenario(fixture("variant-flat.yaml"))));
    }
    THEN("the scenario is still named by its own file") {
      CHECK(s.source_path == fixture("variant.yaml"));
    }
  }
  GIVEN("chain.yaml on variant.yaml on flight.yaml") {
    const Scenario s = load_scenario(fixture("chain.yaml"));
    THEN("each file's keys replace those of the files below it") {
      CHECK(s.name == "chain");
      CHECK(s.duration_ns == 30'000'000'000);     // chain.yaml
      CHECK(s.seed == 4);                         // variant.yaml
      CHECK(s.sensors.sigma.accel_mps2 == 0.2);   // variant.yaml
      CHECK(s.sensors.sigma.gyro_radps == 0.01);  // flight.yaml
      REQUIRE(s.faults.size() == 1);              // variant.yaml's list
    }
  }
}

SCENARIO("bases that cannot be used are refused at the base: key that names them", "[base]") {
  WHEN("two files name each other") {
    const ConfigError e = error_of(fixture("loop-a.yaml"));
    THEN("the base: that closes the loop is named, with the loop") {
      check_error_at(e, fixture("loop-b.yaml"), 4, "base", "closes a loop of bases");
      CHECK_THAT(e.message(), Contains("loop-a.yaml -> " + fixture("loop-b.yaml") + " -> "));
    }
  }
  WHEN("a file names itself") {
    check_error_at(error_of(fixture("loop-self.yaml")), fixture("loop-self.yaml"), 3, "base",
                   "closes a loop of bases");
  }
  WHEN("the base file does not exist") {
    const ConfigError e = error_of(fixture("missing-base.yaml"));
    check_error_at(e, fixture("missing-base.yaml"), 3, "base", "cannot use base file");
    CHECK_THAT(e.message(), Contains(fixture("no-such-file.yaml")));
  }
  WHEN("the base file is not YAML") {
    const ConfigError e = error_of(fixture("on-syntax-error.yaml"));
    check_error_at(e, fixture("on-syntax-error.yaml"), 2, "base", "YAML syntax error");
    CHECK_THAT(e.message(), Contains(fixture("syntax-error.yaml") + ":"));  // and where in it
  }
  WHEN("the base file is not a map") {
    check_error_at(error_of(fixture("on-list.yaml")), fixture("on-list.yaml"), 3, "base",
                   "to hold a map of scenario keys");
  }
  WHEN("base: is not a path") {
    check_error_at(error_of(fixture("base-not-a-path.yaml")), fixture("base-not-a-path.yaml"), 2,
                   "base", "expected a string");
  }
}

SCENARIO("an error names the file and line where the key was written", "[base]") {
  WHEN("the mistake is in the base, under a map both files set") {
    check_error_at(error_of(fixture("on-typo.yaml")), fixture("typo.yaml"), 9,
                   "components.sensors.noize", "unknown key 'noize'");
  }
  WHEN("the mistake is in this file") {
    check_error_at(error_of(fixture("bad-value-here.yaml")), fixture("bad-value-here.yaml"), 5,
                   "faults[0].start_s", "expected a start within the run");
  }
  WHEN("an inherited value no longer fits what this file sets") {
    // flight.yaml's rudder fault starts at 20 s; this file cuts the flight to 15 s.
    check_error_at(error_of(fixture("bad-value-inherited.yaml")), fixture("flight.yaml"), 17,
                   "faults[1].start_s", "expected a start within the run (duration_s 15)");
  }
}

SCENARIO("relative paths are taken from the file that wrote them", "[base]") {
  GIVEN("on-observer.yaml on sub/observer.yaml, whose paths are written from sub/") {
    const Scenario s = load_scenario(fixture("on-observer.yaml"));
    THEN("the aircraft is the one sub/observer.yaml names") {
      CHECK(s.aircraft.name == "smac-fdi");
      CHECK(s.aircraft_path ==
            std::filesystem::path(kSource + "/deploy/aircraft/smac-fdi.yaml").lexically_normal());
    }
    THEN("the diagnoser remembers its file, and the sfdi weights are found from there") {
      REQUIRE(s.diagnosers.size() == 1);
      CHECK(s.diagnosers[0].source_file == fixture("sub/observer.yaml"));
      CHECK(s.diagnosers[0].params_line == 5);
      const fdisim::model::TrimPoint trim =
          fdisim::model::trim_straight_and_level(fdisim::model::AircraftModel(s.aircraft), s.trim);
      CHECK(fdisim::config::make_diagnoser(s, s.diagnosers[0], trim) != nullptr);
    }
  }
}
