// SPDX-License-Identifier: MIT
// Kind `sfdi`: its params are read strictly and the weights file is found next to the
// scenario, with an error naming the file when it is not there.
#include <catch2/catch.hpp>

#include "tests/support/temp_dir.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "config/config_error.h"
#include "config/diagnoser_kinds.h"
#include "config/scenario.h"
#include "model/aircraft_model.h"
#include "model/trim.h"

using namespace fdisim;

namespace {

using fdisim::testing::TempDir;

std::string scenario_text(const std::string& diagnoser) {
  return "name: sfdi-kind\naircraft: " + std::string(FDISIM_SOURCE_DIR) +
         "/deploy/aircraft/smac-fdi.yaml\nduration_s: 5\nbase_rate_hz: 200\nseed: 1\n"
         "components:\n  plant: {}\n  sensors: {noise: true}\n  autopilot: {}\n"
         "diagnosers:\n  - " +
         diagnoser + "\n";
}

std::unique_ptr<diagnosis::Diagnoser> build(const config::Scenario& s) {
  const model::TrimPoint trim =
      model::trim_straight_and_level(model::AircraftModel(s.aircraft), s.trim);
  return config::make_diagnoser(s, s.diagnosers.at(0), trim);
}

}  // namespace

TEST_CASE("sfdi kind reads the weights file relative to the scenario", "[sfdi][unit]") {
  TempDir dir;
  std::filesystem::create_directory(dir.path / "w");
  dir.write("w/weights.txt",
            "sfdi-weights 1\nV 2\nalpha 3\nbeta 4\np 5\nq 6\nr 7\nax 8\nay 9\naz 10\n");
  const config::Scenario s = config::load_scenario(dir.write(
      "s.yaml", scenario_text("{name: sfdi, kind: sfdi, params: {weights: w/weights.txt}}")));
  const auto d = build(s);
  REQUIRE(d);
  CHECK(d->target_names().size() == 9);
  CHECK(d->target_names()[0] == "airspeed");
  CHECK(d->signal_names().size() <= 48);
}

TEST_CASE("sfdi kind names a missing weights file", "[sfdi][unit]") {
  TempDir dir;
  const config::Scenario s = config::load_scenario(
      dir.write("s.yaml", scenario_text("{name: sfdi, kind: sfdi, params: {weights: nope.txt}}")));
  CHECK_THROWS_WITH(build(s), Catch::Contains("nope.txt"));
}

TEST_CASE("sfdi kind rejects unknown keys, bad variants and a rate below the base rate",
          "[sfdi][unit]") {
  TempDir dir;
  CHECK_THROWS_AS(config::load_scenario(dir.write(
                      "a.yaml", scenario_text("{name: sfdi, kind: sfdi, params: {wieghts: x}}"))),
                  config::ConfigError);
  CHECK_THROWS_AS(config::load_scenario(dir.write(
                      "b.yaml", scenario_text("{name: sfdi, kind: sfdi, params: {variant: ekf}}"))),
                  config::ConfigError);
  CHECK_THROWS_WITH(config::load_scenario(dir.write(
                        "c.yaml", scenario_text("{name: sfdi, kind: sfdi, rate_hz: 10}"))),
                    Catch::Contains("base rate"));
}
