// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <cmath>
#include <set>
#include <string>

#include "app/campaign/campaign_draw.h"
#include "app/campaign/campaign_file.h"
#include "config/config_error.h"
#include "config/yaml_reader.h"
#include "tests/campaign/campaign_fixture.h"

using namespace fdisim;
using fdisim::testing::TempDir;

namespace {

// The error of loading a campaign whose dispersions' faults are `faults` (YAML lines).
config::ConfigError error_of(const std::string& campaign_text) {
  TempDir dir("campaign");
  dir.write("base.yaml", testing::tiny_base_yaml());
  const std::string path = dir.write("campaign.yaml", campaign_text);
  try {
    campaign::load_campaign(path);
  } catch (const config::ConfigError& e) {
    return e;
  }
  FAIL("no error for:\n" << campaign_text);
  throw;
}

std::string with_class(const std::string& item) {
  return "name: c\nbase: base.yaml\nruns: 3\nseed: 1\ndispersions:\n  faults:\n    - " + item +
         "\n";
}

}  // namespace

TEST_CASE("campaign file: reads a valid file", "[campaign]") {
  TempDir dir("campaign");
  const campaign::Campaign c = campaign::load_campaign(testing::write_tiny_campaign(dir, 5));
  CHECK(c.name == "tiny");
  CHECK(c.runs == 5);
  CHECK(c.seed == 7);
  REQUIRE(c.classes.size() == 3);
  CHECK(c.classes[0].magnitude_key == "angle_deg");
  CHECK_FALSE(c.classes[0].sensor);
  CHECK(c.classes[1].sensor);
  CHECK(c.classes[1].magnitude_key == "value");
  CHECK(c.classes[2].kind == "none");
  REQUIRE(c.wind);
  CHECK(c.wind->intensities.size() == 2);
  CHECK(c.file_hash.size() == 16);
  CHECK(c.base.diagnosers.size() == 1);
}

TEST_CASE("campaign file: errors name file, line and key", "[campaign]") {
  SECTION("unknown key") {
    const config::ConfigError e = error_of(with_class("{class: a, kind: none, wieght: 2}"));
    CHECK(e.line() == 7);
    CHECK(std::string(e.what()).find("campaign.yaml:7:") != std::string::npos);
    CHECK(e.message().find("wieght") != std::string::npos);
  }
  SECTION("target that is neither surface nor sensor") {
    const config::ConfigError e =
        error_of(with_class("{class: a, targets: [flap], kind: stuck, magnitude: 2, start_s: 1}"));
    CHECK(e.line() == 7);
    CHECK(e.message().find("'flap' is neither a surface") != std::string::npos);
  }
  SECTION("mixed surfaces and sensors") {
    const config::ConfigError e =
        error_of(with_class("{class: a, targets: [rudder, p], kind: stuck, start_s: 1}"));
    CHECK(e.message().find("all surfaces or all sensors") != std::string::npos);
  }
  SECTION("kind needs a magnitude") {
    const config::ConfigError e =
        error_of(with_class("{class: a, targets: [p], kind: bias, start_s: 1}"));
    CHECK(e.message().find("needs 'magnitude'") != std::string::npos);
  }
  SECTION("kind a campaign cannot draw") {
    const config::ConfigError e =
        error_of(with_class("{class: a, targets: [p], kind: signal, magnitude: 1, start_s: 1}"));
    CHECK(e.message().find("sensor fault kind a campaign can draw") != std::string::npos);
  }
  SECTION("magnitude the scenario reader refuses, at the class") {
    const config::ConfigError e = error_of(
        with_class("{class: a, targets: [rudder], kind: stuck, magnitude: [1, 120], start_s: 1}"));
    CHECK(e.line() == 7);
    CHECK(e.message().find("scenario reader refuses") != std::string::npos);
  }
  SECTION("fault that does not fit in the run") {
    const config::ConfigError e = error_of(with_class(
        "{class: a, targets: [p], kind: bias, magnitude: 1, start_s: [1, 3], duration_s: 2}"));
    CHECK(e.message().find("within the base's 4 s run") != std::string::npos);
  }
  SECTION("range the wrong way round") {
    const config::ConfigError e =
        error_of(with_class("{class: a, targets: [p], kind: bias, magnitude: [5, 1], start_s: 1}"));
    CHECK(e.message().find("min <= max") != std::string::npos);
  }
  SECTION("model uncertainty without a diagnoser that has one") {
    const config::ConfigError e = error_of(
        "name: c\nbase: base.yaml\nruns: 3\nseed: 1\ndispersions:\n  model_uncertainty: [0, 0.1]\n"
        "  faults:\n    - {class: a, kind: none}\n");
    CHECK(e.line() == 6);
    CHECK(e.key() == "dispersions.model_uncertainty");
  }
  SECTION("missing base") {
    const config::ConfigError e = error_of("name: c\nbase: nowhere.yaml\nruns: 3\nseed: 1\n");
    CHECK(e.line() == 2);
    CHECK(e.message().find("cannot open") != std::string::npos);
  }
}

TEST_CASE("campaign draw: run i is the same whatever the order", "[campaign]") {
  TempDir dir("campaign");
  const campaign::Campaign c = campaign::load_campaign(testing::write_tiny_campaign(dir, 40));
  const campaign::DrawnRun late = campaign::draw_run(c, 17);
  for (int i = 0; i < 17; ++i) (void)campaign::draw_run(c, i);
  const campaign::DrawnRun again = campaign::draw_run(c, 17);
  CHECK(again.scenario_yaml == late.scenario_yaml);
  CHECK(again.fault_class == late.fault_class);
  // Another run differs (seed at least), and every class comes up over 40 runs.
  CHECK(campaign::draw_run(c, 18).scenario_yaml != late.scenario_yaml);
  std::set<std::string> classes;
  for (int i = 0; i < 40; ++i) {
    const campaign::DrawnRun r = campaign::draw_run(c, i);
    classes.insert(r.fault_class);
    if (r.fault_class == "fault-free") {
      CHECK(r.scenario.faults.empty());
    } else {
      REQUIRE(r.scenario.faults.size() == 1);
      const config::FaultSpec& f = r.scenario.faults[0];
      CHECK(f.start_ns >= 1'000'000'000);
      CHECK(f.start_ns <= 2'000'000'000);
      if (r.fault_class == "aileron-stuck") {
        CHECK(std::abs(f.surface_fault.angle_rad) >= 3.0 * config::kDegToRad - 1e-12);
        CHECK(std::abs(f.surface_fault.angle_rad) <= 6.0 * config::kDegToRad + 1e-12);
        CHECK(f.end_ns == config::kNever);
      } else {
        CHECK(f.is_sensor_fault());
        CHECK(f.end_ns - f.start_ns >= 1'000'000'000);
        CHECK(f.end_ns - f.start_ns <= 1'500'000'000);
      }
    }
    // The stored text is the scenario reader's own: it reads back to the same text.
    CHECK(config::to_yaml(config::load_scenario_text(r.scenario_yaml, c.base.source_path)) ==
          r.scenario_yaml);
  }
  CHECK(classes.size() == 3);
}
