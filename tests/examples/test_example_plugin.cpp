// SPDX-License-Identifier: MIT
// The example plugin diagnoser (examples/residual_threshold): loaded by the unchanged fdisim
// executable from the scenario's `plugins:`, scored in the summary, and the same in one
// process per component under `fdisim launch`.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/dds/process_fixture.h"

using namespace fdisim::testing;

namespace {

const std::string kScenario = source_path("examples/residual_threshold/scenario.yaml");

nlohmann::json summary(const std::string& dir) {
  std::ifstream in(dir + "/summary.json");
  REQUIRE(in);
  return nlohmann::json::parse(in);
}

void use_plugin_path() { ::setenv("FDISIM_PLUGIN_PATH", FDISIM_EXAMPLE_PLUGIN_DIR, 1); }

}  // namespace

TEST_CASE("the example plugin runs in fdisim run and is scored") {
  use_plugin_path();
  const std::string dir = scratch_dir("plugin-run");
  Process run({fdisim_exe(), "run", kScenario, "--out", dir + "/run", "-q"}, dir + "/run.log");
  INFO(run.log());
  REQUIRE(run.wait(120) == 0);
  const nlohmann::json d = summary(dir + "/run")["diagnosis"]["rates"];
  CHECK(d["kind"] == "residual_threshold");
  CHECK(d["false_alarms"] == 0);
  const nlohmann::json f = d["faults"][0];
  CHECK(f["isolated_as"] == "p");
  CHECK(f["detection_delay_s"].get<double>() < 2.0);
  CHECK(f["removal_delay_s"].get<double>() < 2.0);
}

TEST_CASE("the example plugin gives the same fingerprint under fdisim launch") {
  use_plugin_path();
  const std::string dir = scratch_dir("plugin-launch");
  Process run({fdisim_exe(), "run", kScenario, "--out", dir + "/run", "-q"}, dir + "/run.log");
  REQUIRE(run.wait(120) == 0);
  Process launch({fdisim_exe(), "launch", kScenario, "--out", dir + "/launch", "-q"},
                 dir + "/launch.log");
  INFO(launch.log());
  REQUIRE(launch.wait(180) == 0);
  CHECK(summary(dir + "/launch")["fingerprint"] == summary(dir + "/run")["fingerprint"]);
}

TEST_CASE("a plugin that cannot be found is a bad input naming the file and line") {
  ::unsetenv("FDISIM_PLUGIN_PATH");
  const std::string dir = scratch_dir("plugin-missing");
  Process run({fdisim_exe(), "run", kScenario, "--out", dir + "/run", "-q"}, dir + "/run.log");
  CHECK(run.wait(60) == 2);
  CHECK_THAT(run.log(),
             Catch::Contains("scenario.yaml:6:") &&
                 Catch::Contains("plugin 'fdisim_example_residual_threshold' not found") &&
                 Catch::Contains("FDISIM_PLUGIN_PATH"));
}
