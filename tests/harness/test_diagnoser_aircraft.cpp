// SPDX-License-Identifier: MIT
// A diagnoser's own aircraft (`aircraft:` of its entry): the model error a diagnoser is built
// with, apart from the truth the plant flies.
#include <catch2/catch.hpp>

#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "app/harness/harness.h"
#include "config/config_error.h"
#include "config/scenario.h"
#include "tests/support/temp_dir.h"

using namespace fdisim;
using Catch::Matchers::Contains;

namespace {

const std::string kSource = FDISIM_SOURCE_DIR;
const std::string kLock = kSource + "/deploy/scenarios/emmae-aileron2-lock.yaml";
const std::string kRupp = kSource + "/deploy/aircraft/rupp.yaml";

std::string text_of(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// emmae-aileron2-lock with its diagnoser given `aircraft_line` (an `aircraft: ...` entry key),
// the base's preset (paper) named as the base names it.
std::string lock_with_aircraft(const std::string& aircraft_line) {
  return "name: lock-own-aircraft\n"
         "base: " +
         kLock +
         "\n"
         "duration_s: 6\n"
         "diagnosers:\n"
         "  - name: emmae\n"
         "    kind: emmae\n"
         "    rate_hz: 200\n" +
         aircraft_line +
         "    params: {preset: paper, actuators: [aileron, aileron2, rudder, rudder2], sensors: "
         "[p, p2, "
         "r, r2]}\n";
}

std::string lock_short() { return "name: lock-own-aircraft\nbase: " + kLock + "\nduration_s: 6\n"; }

}  // namespace

SCENARIO("a diagnoser given the truth's aircraft file says what it says without one") {
  testing::TempDir dir("diag-aircraft");
  const harness::Result plain = harness::run_scenario(dir.write("plain.yaml", lock_short()));
  const harness::Result own = harness::run_scenario(
      dir.write("own.yaml", lock_with_aircraft("    aircraft: " + kRupp + "\n")));
  REQUIRE(own.scenario.diagnosers.at(0).has_aircraft);
  // The scenario's surfaces: clones (aileron2, rudder2) reach the diagnoser's aircraft too.
  CHECK(own.scenario.diagnosers[0].aircraft.surfaces.size() == 5);
  const harness::Table& a = plain.signals.at("diagnosis_emmae");
  const harness::Table& b = own.signals.at("diagnosis_emmae");
  for (const char* column : {"p_aileron2", "param_aileron2", "declared"}) {
    INFO(column);
    CHECK(a.column(column) == b.column(column));
  }
  // The text differs (the entry has an aircraft), so the run id and fingerprint do.
  CHECK(plain.run.fingerprint != own.run.fingerprint);
}

SCENARIO("a diagnoser's model error moves its estimates and leaves the truth alone") {
  testing::TempDir dir("diag-aircraft");
  // 10 % more aileron authority in the diagnoser's model than the aircraft has.
  std::string aircraft = text_of(kRupp);
  const std::regex aileron_dcl("dCl: 0\\.1( |$)");
  REQUIRE(std::regex_search(aircraft, aileron_dcl));
  aircraft = std::regex_replace(aircraft, aileron_dcl, "dCl: 0.11$1",
                                std::regex_constants::format_first_only);
  const std::string model = dir.write("model.yaml", aircraft);
  const harness::Result plain = harness::run_scenario(dir.write("plain.yaml", lock_short()));
  const harness::Result own = harness::run_scenario(
      dir.write("own.yaml", lock_with_aircraft("    aircraft: model.yaml\n")));
  CHECK(plain.signals.at("aircraft_state").column("p_radps") ==
        own.signals.at("aircraft_state").column("p_radps"));
  CHECK(plain.signals.at("diagnosis_emmae").column("xhat_p_radps") !=
        own.signals.at("diagnosis_emmae").column("xhat_p_radps"));
}

SCENARIO("a diagnoser's aircraft is written into the resolved scenario and read back") {
  testing::TempDir dir("diag-aircraft");
  const config::Scenario s = config::load_scenario(
      dir.write("own.yaml", lock_with_aircraft("    aircraft: " + kRupp + "\n")));
  const std::string text = config::to_yaml(s);
  CHECK_THAT(text, Contains("rate_hz: 200\n    aircraft:"));
  const config::Scenario again = config::load_scenario_text(text, (dir.path / "r.yaml").string());
  CHECK(config::to_yaml(again) == text);
  // Without one, the entry is written as before (run ids of existing scenarios hold).
  const config::Scenario plain = config::load_scenario(kLock);
  CHECK_THAT(config::to_yaml(plain), !Contains("    aircraft:"));
}

SCENARIO("a diagnoser's aircraft must have the scenario's surfaces and trim") {
  testing::TempDir dir("diag-aircraft");
  const std::string other = kSource + "/deploy/aircraft/smac-fdi.yaml";
  const std::string path =
      dir.write("wrong.yaml", lock_with_aircraft("    aircraft: " + other + "\n"));
  try {
    (void)config::load_scenario(path);
    FAIL("accepted an aircraft with other surfaces");
  } catch (const config::ConfigError& e) {
    CHECK(e.file() == path);
    CHECK(e.line() == 8);
    CHECK_THAT(e.message(), Contains("scenario aircraft's surfaces") && Contains("aileron2"));
  }
  std::string weak = text_of(kRupp);
  weak = std::regex_replace(weak, std::regex("max_thrust_N: [0-9.]+"), "max_thrust_N: 5.0");
  dir.write("weak.yaml", weak);
  const std::string no_trim =
      dir.write("no-trim.yaml", lock_with_aircraft("    aircraft: weak.yaml\n"));
  CHECK_THROWS_WITH(config::load_scenario(no_trim),
                    Contains("no-trim.yaml:8:") && Contains("does not trim"));
  CHECK_THROWS_WITH(config::load_scenario(
                        dir.write("none.yaml", lock_with_aircraft("    aircraft: missing.yaml\n"))),
                    Contains("cannot open aircraft file"));
}
