// SPDX-License-Identifier: MIT
// Sensor faults and redundant sensors in the scenario file: values, units, bad inputs.
#include <catch2/catch.hpp>

#include "tests/support/temp_dir.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "config/config_error.h"
#include "config/scenario.h"
#include "numerics/units.h"
#include "tests/support/fault_scenario_head.h"

using Catch::Matchers::Contains;
using fdisim::config::ConfigError;
using fdisim::config::kNever;
using fdisim::config::load_scenario;
using fdisim::config::Scenario;
using fdisim::config::to_yaml;

namespace {

const std::string kSource = FDISIM_SOURCE_DIR;
using fdisim::numerics::kDegToRad;

using fdisim::testing::TempDir;

using fdisim::testing::fault_scenario_head;

Scenario load_text(const TempDir& dir, const std::string& text) {
  return load_scenario(dir.write("s.yaml", text));
}

// The error of a scenario with these lines after the head (line 10 on).
ConfigError error_of(const std::string& faults, const std::string& sensors = "noise: true") {
  const TempDir dir;
  const std::string path = dir.write("s.yaml", fault_scenario_head(sensors) + faults);
  try {
    (void)load_scenario(path);
  } catch (const ConfigError& e) {
    CHECK_THAT(e.what(), Contains(path + ":" + std::to_string(e.line()) + ":"));
    return e;
  }
  FAIL("no ConfigError for\n" << faults);
  throw std::logic_error("unreachable");
}

void check_round_trip(const Scenario& s) {
  const TempDir dir;
  const std::string text = to_yaml(s);
  INFO(text);
  CHECK(to_yaml(load_scenario(dir.write("resolved.yaml", text))) == text);
}

}  // namespace

SCENARIO("Sensor faults are read in the channel's file units and kept in SI") {
  const TempDir dir;
  const Scenario s = load_text(
      dir,
      fault_scenario_head("extra: [{name: p2, channel: p}, {name: r2, channel: r, sigma: 2}]") +
          "  - {sensor: p, kind: bias, value: 5, start_s: 10}\n"
          "  - {sensor: az, kind: bias, value: 1, start_s: 5, end_s: 6}\n"
          "  - {sensor: q, kind: drift, rate: 2, start_s: 1}\n"
          "  - {sensor: airspeed, kind: stuck, start_s: 2, end_s: 3}\n"
          "  - {sensor: r2, kind: hard_failure, sigma: 4.58, start_s: 0.0123}\n"
          "  - {sensor: p2, kind: signal, mode: replace, offset: 28.64788975654116,\n"
          "     amplitude: 28.64788975654116, frequency_radps: 2, start_s: 4.5}\n"
          "  - {sensor: altitude, kind: signal, amplitude: 0.7, frequency_radps: 0.3,\n"
          "     phase_deg: 90, start_s: 7}\n"
          "  - {sensor: alpha, kind: bias, value: -1.5, start_s: 0}\n");
  REQUIRE(s.faults.size() == 8);
  CHECK(s.faults[0].sensor == "p");
  CHECK(s.faults[0].surface.empty());
  CHECK(s.faults[0].sensor_fault.value == 5 * kDegToRad);  // deg/s in the file
  CHECK(s.faults[1].sensor_fault.value == 1.0);            // m/s^2
  CHECK(s.faults[2].sensor_fault.rate_per_s == 2 * kDegToRad);
  CHECK(s.faults[3].kind_name() == "stuck");
  CHECK(s.faults[4].sensor_fault.sigma == 4.58 * kDegToRad);
  CHECK(fdisim::fields::name_of(s.faults[5].sensor_fault.mode) == std::string("replace"));
  CHECK(s.faults[5].sensor_fault.offset == Approx(0.5).epsilon(1e-15));  // Rupp's 0.5 rad/s
  CHECK(s.faults[5].sensor_fault.omega_radps == 2.0);
  CHECK(fdisim::fields::name_of(s.faults[6].sensor_fault.mode) == std::string("add"));
  CHECK(s.faults[6].sensor_fault.offset == 0.0);
  CHECK(s.faults[6].sensor_fault.amplitude == 0.7);  // m
  CHECK(s.faults[6].sensor_fault.phase_rad == 90 * kDegToRad);
  CHECK(s.faults[7].sensor_fault.value == -1.5 * kDegToRad);
  REQUIRE(s.sensors.extra.size() == 2);
  CHECK(s.sensors.extra[0].sigma == s.sensors.sigma.gyro_radps);  // the channel's default
  CHECK(s.sensors.extra[1].sigma == 2 * kDegToRad);
  CHECK(s.faults[4].end_ns == kNever);
  check_round_trip(s);
  THEN("the resolved text writes each sensor fault with its own keys") {
    const std::string text = to_yaml(s);
    CHECK_THAT(text, Contains("{sensor: p, kind: bias, value: 5, start_s: 10}"));
    CHECK_THAT(text, Contains("{sensor: airspeed, kind: stuck, start_s: 2, end_s: 3}"));
    CHECK_THAT(text, Contains("extra:"));
  }
}

SCENARIO("A scenario without redundant sensors writes no extra key (its run id holds)") {
  const Scenario s = load_scenario(kSource + "/deploy/scenarios/straight-and-level.yaml");
  CHECK_THAT(to_yaml(s), !Contains("extra"));
}

TEST_CASE("Bad sensor faults and redundant sensors name the file, line and key") {
  SECTION("unknown sensor") {
    const ConfigError e = error_of("  - {sensor: gyro_p, kind: bias, value: 1, start_s: 1}\n");
    CHECK(e.line() == 10);
    CHECK(e.key() == "faults[0].sensor");
    CHECK_THAT(e.message(), Contains("unknown sensor 'gyro_p' (channels: airspeed, alpha, beta, "
                                     "p, q, r, ax, ay, az, roll, pitch, yaw, altitude"));
  }
  SECTION("unknown redundant sensor lists the redundant ones") {
    const ConfigError e =
        error_of("  - {sensor: p3, kind: stuck, start_s: 1}\n", "extra: [{name: p2, channel: p}]");
    CHECK_THAT(e.message(), Contains("redundant sensors: p2"));
  }
  SECTION("both a surface and a sensor") {
    const ConfigError e = error_of("  - {surface: rudder, sensor: r, kind: stuck, start_s: 1}\n");
    CHECK(e.key() == "faults[0].sensor");
    CHECK_THAT(e.message(), Contains("not both"));
  }
  SECTION("neither a surface nor a sensor") {
    const ConfigError e = error_of("  - {kind: stuck, start_s: 1}\n");
    CHECK(e.key() == "faults[0]");
    CHECK_THAT(e.message(), Contains("missing required key 'surface' or 'sensor'"));
  }
  SECTION("a sensor fault without its kind") {
    const ConfigError e = error_of("  - {sensor: p, value: 1, start_s: 1}\n");
    CHECK_THAT(e.message(), Contains("missing required key 'kind'"));
  }
  SECTION("unknown kind") {
    const ConfigError e = error_of("  - {sensor: p, kind: floating, start_s: 1}\n");
    CHECK(e.key() == "faults[0].kind");
    CHECK_THAT(e.message(), Contains("bias, drift, stuck, hard_failure, signal"));
  }
  SECTION("a key of another kind") {
    const ConfigError e = error_of("  - {sensor: p, kind: bias, value: 1, rate: 2, start_s: 1}\n");
    CHECK(e.key() == "faults[0].rate");
    CHECK_THAT(e.message(), Contains("it belongs to kind drift"));
  }
  SECTION("a surface key on a sensor fault") {
    const ConfigError e = error_of("  - {sensor: p, kind: stuck, angle_deg: 1, start_s: 1}\n");
    CHECK(e.key() == "faults[0].angle_deg");
    CHECK_THAT(e.message(), Contains("unknown key 'angle_deg'"));
  }
  SECTION("bias without value") {
    const ConfigError e = error_of("  - {sensor: p, kind: bias, start_s: 1}\n");
    CHECK_THAT(e.message(), Contains("missing required key 'value'"));
  }
  SECTION("negative noise sigma") {
    const ConfigError e = error_of("  - {sensor: p, kind: hard_failure, sigma: -1, start_s: 1}\n");
    CHECK(e.key() == "faults[0].sigma");
    CHECK_THAT(e.message(), Contains(">= 0"));
  }
  SECTION("a signal with neither offset nor amplitude") {
    const ConfigError e =
        error_of("  - {sensor: ax, kind: signal, frequency_radps: 1, start_s: 1}\n");
    CHECK_THAT(e.message(), Contains("needs 'offset' or 'amplitude'"));
    CHECK_THAT(e.message(), Contains("in m/s^2"));
  }
  SECTION("unknown signal mode") {
    const ConfigError e =
        error_of("  - {sensor: ax, kind: signal, offset: 1, mode: multiply, start_s: 1}\n");
    CHECK(e.key() == "faults[0].mode");
  }
  SECTION("negative start and end before start") {
    CHECK(error_of("  - {sensor: p, kind: stuck, start_s: -1}\n").key() == "faults[0].start_s");
    const ConfigError e = error_of("  - {sensor: p, kind: stuck, start_s: 5, end_s: 4}\n");
    CHECK(e.key() == "faults[0].end_s");
    CHECK_THAT(e.message(), Contains("expected end_s > start_s"));
  }
  SECTION("overlapping faults on one sensor") {
    const ConfigError e = error_of(
        "  - {sensor: q, kind: bias, value: 1, start_s: 1, end_s: 5}\n"
        "  - {sensor: q, kind: drift, rate: 1, start_s: 4}\n");
    CHECK(e.line() == 11);
    CHECK(e.key() == "faults[1]");
    CHECK_THAT(e.message(), Contains("this fault on sensor 'q' over [4, end) s overlaps "
                                     "faults[0] (line 10) over [1, 5) s"));
  }
  SECTION("a sensor and a surface may share a window; one sensor's faults may abut") {
    const TempDir dir;
    const Scenario s = load_text(dir, fault_scenario_head("noise: true") +
                                          "  - {sensor: q, kind: bias, value: 1, start_s: 1, "
                                          "end_s: 5}\n"
                                          "  - {sensor: q, kind: stuck, start_s: 5}\n"
                                          "  - {surface: rudder, kind: floating, start_s: 1}\n");
    CHECK(s.faults.size() == 3);
  }
  SECTION("sensor faults need the sensors component") {
    const TempDir dir;
    const std::string path =
        dir.write("s.yaml", "name: t\naircraft: " + kSource +
                                "/deploy/aircraft/smac-fdi.yaml\nduration_s: 20\nseed: 3\n"
                                "components: {plant: {}}\nfaults:\n"
                                "  - {sensor: p, kind: stuck, start_s: 1}\n");
    CHECK_THROWS_WITH(load_scenario(path), Contains("needs the sensors component"));
  }
  SECTION("a redundant sensor named like a channel, twice, or on an unknown channel") {
    CHECK_THAT(error_of("", "extra: [{name: q, channel: p}]").message(),
               Contains("not a channel name"));
    CHECK_THAT(error_of("", "extra: [{name: p2, channel: p}, {name: p2, channel: p}]").message(),
               Contains("duplicate sensor name 'p2'"));
    CHECK(error_of("", "extra: [{name: p2, channel: gyro}]").key() ==
          "components.sensors.extra[0].channel");
    CHECK(error_of("", "extra: [{name: p2, channel: p, sigma: -1}]").key() ==
          "components.sensors.extra[0].sigma");
  }
  SECTION("more than 8 redundant sensors") {
    std::string extra = "extra: [";
    for (int i = 0; i < 9; ++i)
      extra += (i ? ", " : "") + std::string("{name: s") + std::to_string(i) + ", channel: q}";
    CHECK_THAT(error_of("", extra + "]").message(), Contains("at most 8 redundant sensors"));
  }
  SECTION("more than 16 faults beginning at one step") {
    std::string faults;
    const char* channels[] = {"airspeed", "alpha", "beta", "p",     "q",   "r",       "ax",
                              "ay",       "az",    "roll", "pitch", "yaw", "altitude"};
    for (const char* c : channels) {
      faults += std::string("  - {sensor: ") + c + ", kind: stuck, start_s: 1}\n";
    }
    for (const char* s : {"aileron1", "aileron2", "elevator1", "rudder"}) {
      faults += std::string("  - {surface: ") + s + ", kind: floating, start_s: 1}\n";
    }
    CHECK_THAT(error_of(faults).message(),
               Contains("more than 16 faults begin or end at step 200"));
  }
}

namespace {

// A scenario with this wind: section (from line 10 on).
std::string wind_scenario(const std::string& wind) {
  return "name: t\n"
         "aircraft: " +
         kSource +
         "/deploy/aircraft/smac-fdi.yaml\n"
         "duration_s: 20\n"
         "seed: 3\n"
         "components:\n"
         "  plant: {}\n"
         "  sensors: {}\n"
         "faults: []\n"
         "wind:\n" +
         wind;
}

ConfigError wind_error(const std::string& wind) {
  const TempDir dir;
  try {
    (void)load_scenario(dir.write("w.yaml", wind_scenario(wind)));
  } catch (const ConfigError& e) {
    return e;
  }
  FAIL("no ConfigError for\n" << wind);
  throw std::logic_error("unreachable");
}

}  // namespace

SCENARIO("The wind section: constant, Dryden by level, W20 or sigmas, and the papers' gusts") {
  const TempDir dir;
  GIVEN("the SFDI gust and moderate turbulence") {
    const Scenario s = load_scenario(dir.write(
        "w.yaml", wind_scenario("  constant_N_mps: [1, -2, 0.5]\n"
                                "  dryden: {intensity: moderate}\n"
                                "  gusts:\n"
                                "    - {amplitude_mps: [3.5, 3.5, 3.0], length_m: [120, 120, 80],"
                                " start_s: 10}\n")));
    CHECK(s.wind.enabled);
    CHECK(s.wind.constant_N_mps == Eigen::Vector3d(1, -2, 0.5));
    REQUIRE(s.wind.dryden);
    CHECK(s.wind.dryden->wind_speed_20ft_mps == 15.4);  // moderate
    CHECK_FALSE(s.wind.dryden->intensity);
    REQUIRE(s.wind.gusts.size() == 1);
    CHECK(s.wind.gusts[0].amplitude_mps == Eigen::Vector3d(3.5, 3.5, 3.0));
    CHECK(s.wind.gusts[0].length_m == Eigen::Vector3d(120, 120, 80));
    CHECK(s.wind.gusts[0].start_ns == 10'000'000'000);
    CHECK(s.wind.gusts[0].frame == "body");
    CHECK(s.wind.gusts[0].shape == "ramp_hold");
    check_round_trip(s);
  }
  GIVEN("explicit sigmas and scale lengths, and a 25 %-of-cruise gust in NED") {
    const Scenario s = load_scenario(dir.write(
        "w.yaml", wind_scenario("  dryden: {sigma_mps: [2.5, 2.5, 1.81], scale_length_m: "
                                "[200, 200, 50]}\n"
                                "  gusts: [{amplitude_mps: [0, 7.5, 0], length_m: [60, 60, 60],"
                                " start_s: 5, frame: ned, shape: full_cosine}]\n")));
    REQUIRE(s.wind.dryden);
    CHECK(s.wind.dryden->sigma_mps == Eigen::Vector3d(2.5, 2.5, 1.81));
    CHECK_FALSE(s.wind.dryden->wind_speed_20ft_mps);
    CHECK(s.wind.gusts[0].frame == "ned");
    check_round_trip(s);
  }
  GIVEN("W20 given directly") {
    const Scenario s = load_scenario(
        dir.write("w.yaml", wind_scenario("  dryden: {wind_speed_20ft_mps: 18.1}\n")));
    REQUIRE(s.wind.dryden);
    CHECK(s.wind.dryden->wind_speed_20ft_mps == 18.1);
    CHECK(s.wind.constant_N_mps == Eigen::Vector3d::Zero());
    check_round_trip(s);
  }
  GIVEN("no wind section") {
    const Scenario s = load_scenario(kSource + "/deploy/scenarios/straight-and-level.yaml");
    CHECK_FALSE(s.wind.enabled);
    CHECK_THAT(to_yaml(s), !Contains("wind"));
  }
}

TEST_CASE("Bad wind sections name the line and the key") {
  CHECK(wind_error("  constant_N_mps: [1, 2]\n").key() == "wind.constant_N_mps");
  CHECK_THAT(wind_error("  constant_N_mps: [1, 2]\n").message(),
             Contains("expected a list of 3 numbers, found 2 items"));
  const ConfigError both = wind_error("  dryden: {intensity: light, wind_speed_20ft_mps: 3}\n");
  CHECK(both.key() == "wind.dryden");
  CHECK_THAT(both.message(), Contains("exactly one of 'intensity'"));
  CHECK(wind_error("  dryden: {intensity: stormy}\n").key() == "wind.dryden.intensity");
  CHECK(wind_error("  dryden: {sigma_mps: [1, 1, 1]}\n")
            .message()
            .find("missing required key 'scale_length_m'") != std::string::npos);
  CHECK(wind_error("  dryden: {intensity: light, scale_length_m: [1, 1, 1]}\n").key() ==
        "wind.dryden.scale_length_m");
  CHECK(wind_error("  gusts: [{amplitude_mps: [1, 1, 1], length_m: [0, 1, 1], start_s: 1}]\n")
            .key() == "wind.gusts[0].length_m[0]");
  CHECK(wind_error("  gusts: [{amplitude_mps: [1, 1, 1], start_s: -2}]\n").key() ==
        "wind.gusts[0].start_s");
  CHECK(wind_error("  gusts: [{amplitude_mps: [1, 1, 1], start_s: 30}]\n").key() ==
        "wind.gusts[0].start_s");
  CHECK(wind_error("  gusts: [{amplitude_mps: [1, 1, 1], start_s: 1, frame: wind}]\n").key() ==
        "wind.gusts[0].frame");
  CHECK(wind_error("  turbulence: {}\n").key() == "wind.turbulence");
}

namespace {

std::string clone_scenario(const std::string& surfaces, const std::string& faults = "") {
  return "name: t\n"
         "aircraft: " +
         kSource +
         "/deploy/aircraft/rupp.yaml\n"
         "duration_s: 20\n"
         "seed: 3\n"
         "components: {plant: {}}\n"
         "surfaces:\n" +
         surfaces + "faults:\n" + faults;
}

ConfigError clone_error(const std::string& surfaces) {
  const TempDir dir;
  try {
    (void)load_scenario(dir.write("c.yaml", clone_scenario(surfaces)));
  } catch (const ConfigError& e) {
    CHECK(e.line() == 7);
    return e;
  }
  FAIL("no ConfigError for\n" << surfaces);
  throw std::logic_error("unreachable");
}

}  // namespace

SCENARIO("Redundant surfaces are clones with efficiencies, appended to the aircraft's") {
  const TempDir dir;
  const Scenario s = load_scenario(dir.write(
      "c.yaml", clone_scenario("  - {name: elevator2, clone_of: elevator, efficiency: 0.9}\n"
                               "  - {name: elevator3, clone_of: elevator, efficiency: 1.1}\n",
                               "  - {surface: elevator3, kind: lock_in_place, start_s: 1}\n")));
  REQUIRE(s.aircraft.surfaces.size() == 5);
  CHECK(s.aircraft.surfaces[3].name == "elevator2");
  CHECK(s.aircraft.surfaces[3].group == "elevator");
  CHECK(s.aircraft.surfaces[3].dCm == 0.162 * 0.9);
  CHECK(s.aircraft.surfaces[4].dCm == 0.162 * 1.1);
  CHECK(s.faults[0].surface == "elevator3");
  // The resolved scenario inlines the aircraft with its clones and has no surfaces: section.
  const std::string text = to_yaml(s);
  CHECK_THAT(text, !Contains("clone_of"));
  check_round_trip(s);
  CHECK(load_scenario(dir.write("r.yaml", text)).aircraft.surfaces.size() == 5);
}

TEST_CASE("Bad surface clones name the line and the key") {
  CHECK_THAT(clone_error("  - {name: e2, clone_of: elevon}\n").message(),
             Contains("unknown surface 'elevon' (surfaces of aircraft 'rupp': aileron, "
                      "elevator, rudder)"));
  CHECK(clone_error("  - {name: rudder, clone_of: elevator}\n").key() == "surfaces[0].name");
  CHECK(clone_error("  - {name: e2, clone_of: elevator, efficiency: 0}\n").key() ==
        "surfaces[0].efficiency");
  CHECK(clone_error("  - {name: e2, clone_of: elevator, factor: 2}\n").key() ==
        "surfaces[0].factor");
  std::string many;
  for (int i = 0; i < 10; ++i) {
    many += "  - {name: e" + std::to_string(i) + ", clone_of: elevator}\n";
  }
  const TempDir dir;
  CHECK_THROWS_WITH(load_scenario(dir.write("m.yaml", clone_scenario(many))),
                    Contains("at most 12 surfaces"));
}
