// SPDX-License-Identifier: MIT
// The scenario's lists declared once: faults, sensors.extra, wind.dryden and test_inputs are
// read and written through their field tables; what an entry cannot check alone is checked
// after the read, at the key it is about.
#include <catch2/catch.hpp>

#include "tests/support/temp_dir.h"

#include <algorithm>
#include <string>
#include <vector>

#include "config/config_error.h"
#include "config/describe.h"
#include "config/fault_fields.h"
#include "config/scenario.h"
#include "tests/support/fault_scenario_head.h"

using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using fdisim::config::ConfigError;
using fdisim::config::load_scenario;
using fdisim::config::Scenario;
using fdisim::config::to_yaml;
using fdisim::plant::SensorFaultKind;
using fdisim::plant::SurfaceFaultKind;
using fdisim::testing::TempDir;
namespace fields = fdisim::fields;

namespace {

const std::string kSource = FDISIM_SOURCE_DIR;

using fdisim::testing::fault_scenario_head;

ConfigError error_of(const std::string& rest, const std::string& sensors = "noise: true") {
  const TempDir dir;
  const std::string path = dir.write("s.yaml", fault_scenario_head(sensors) + rest);
  try {
    (void)load_scenario(path);
  } catch (const ConfigError& e) {
    CHECK_THAT(e.what(), Contains(path + ":" + std::to_string(e.line()) + ":"));
    return e;
  }
  FAIL("no ConfigError for\n" << rest);
  throw std::logic_error("unreachable");
}

Scenario load(const TempDir& dir, const std::string& rest, const std::string& sensors) {
  return load_scenario(dir.write("s.yaml", fault_scenario_head(sensors) + rest));
}

}  // namespace

SCENARIO("A bad key in a fault names the fault's index and the known keys of its kind") {
  GIVEN("a misspelt key on the second fault, a sensor fault") {
    const ConfigError e = error_of(
        "  - {surface: aileron1, kind: floating, start_s: 1}\n"
        "  - {sensor: p, kind: signal, offset: 1, phase_dg: 2, start_s: 1}\n");
    CHECK(e.line() == 11);
    CHECK(e.key() == "faults[1].phase_dg");
    CHECK_THAT(e.message(),
               Contains("unknown key 'phase_dg', did you mean 'phase_deg'? (known keys: sensor, "
                        "kind, offset, amplitude, frequency_radps, phase_deg, mode, start_s, "
                        "end_s)"));
  }
  GIVEN("a key of another kind on the third fault") {
    const ConfigError e = error_of(
        "  - {surface: aileron1, kind: floating, start_s: 1, end_s: 2}\n"
        "  - {surface: rudder, kind: floating, start_s: 1}\n"
        "  - {surface: aileron1, kind: hard_over, to: max, factor: 0.5, start_s: 3}\n");
    CHECK(e.key() == "faults[2].factor");
    CHECK_THAT(e.message(), Contains("(it belongs to kind loss_of_effectiveness; known keys of "
                                     "hard_over: surface, kind, to, start_s, end_s)"));
  }
}

SCENARIO("A fault's kind must be one of its target's kinds") {
  THEN("a sensor kind on a surface is refused, with the surface kinds") {
    const ConfigError e = error_of("  - {surface: aileron1, kind: bias, value: 1, start_s: 1}\n");
    CHECK(e.key() == "faults[0].kind");
    CHECK_THAT(e.message(), Contains("expected one of: stuck, lock_in_place, floating, hard_over, "
                                     "loss_of_effectiveness, oscillating, found 'bias'"));
  }
  THEN("a surface kind on a sensor is refused, with the sensor kinds") {
    const ConfigError e = error_of("  - {sensor: q, kind: floating, start_s: 1}\n");
    CHECK(e.key() == "faults[0].kind");
    CHECK_THAT(e.message(),
               Contains("expected one of: bias, drift, stuck, hard_failure, signal, found "
                        "'floating'"));
  }
  THEN("`none`, the ground truth's name of no fault, is no kind of either") {
    CHECK_THAT(error_of("  - {surface: rudder, kind: none, start_s: 1}\n").message(),
               Contains("found 'none'"));
    CHECK_THAT(error_of("  - {sensor: q, kind: none, start_s: 1}\n").message(),
               Contains("found 'none'"));
  }
}

TEST_CASE("Each fault kind's keys come from the one table") {
  using fdisim::config::fault_keys;
  using Keys = std::vector<std::string>;
  CHECK(fault_keys(SurfaceFaultKind::hard_over) ==
        Keys{"surface", "kind", "to", "start_s", "end_s"});
  CHECK(fault_keys(SurfaceFaultKind::floating) == Keys{"surface", "kind", "start_s", "end_s"});
  CHECK(fault_keys(SensorFaultKind::bias) == Keys{"sensor", "kind", "value", "start_s", "end_s"});
  // The key reference lists each kind's own keys, led by the kind's name.
  const auto section = fdisim::config::find_section("faults");
  REQUIRE(section);
  for (SurfaceFaultKind kind : fields::values_list<SurfaceFaultKind>("none")) {
    const Keys keys = fault_keys(kind);
    for (std::size_t i = 2; i + 2 < keys.size(); ++i) {
      const auto& rows = section->table.fields;
      const auto row =
          std::find_if(rows.begin(), rows.end(), [&](const auto& r) { return r.key == keys[i]; });
      REQUIRE(row != rows.end());
      CHECK_THAT(row->doc, StartsWith(std::string(fields::name_of(kind)) + ": "));
    }
  }
}

SCENARIO("Redundant sensors, turbulence and test inputs are read through their tables") {
  const TempDir dir;
  GIVEN("a redundant sensor without sigma, light turbulence and a test input") {
    const Scenario s = load(dir,
                            "  - {sensor: p2, kind: bias, value: 1, start_s: 1}\n"
                            "wind:\n"
                            "  dryden: {intensity: light}\n"
                            "test_inputs:\n"
                            "  - {surface: rudder, amplitude_deg: -5, frequency_radps: 1}\n",
                            "extra: [{name: p2, channel: p}]");
    THEN("defaults that depend on other keys are filled in after the read") {
      REQUIRE(s.sensors.extra.size() == 1);
      CHECK(s.sensors.extra[0].sigma == s.sensors.sigma.gyro_radps);
      REQUIRE(s.wind.dryden);
      CHECK(s.wind.dryden->wind_speed_20ft_mps == 7.7);
      REQUIRE(s.test_inputs.size() == 1);
      CHECK(s.test_inputs[0].surface_index == 4);  // rudder, the aircraft's fifth
    }
    THEN("the resolved text names the W20, not the level") {
      const std::string text = to_yaml(s);
      CHECK_THAT(text, Contains("dryden: {wind_speed_20ft_mps: 7.7}"));
      CHECK_THAT(text, Contains("- {name: p2, channel: p, sigma: "));
      CHECK_THAT(text, Contains("surface: rudder\n"));
      CHECK(to_yaml(load_scenario(dir.write("resolved.yaml", text))) == text);
    }
  }
  THEN("a bad key in a redundant sensor or a test input names its entry and the known keys") {
    const ConfigError extra = error_of("[]\n", "extra: [{name: p2, channel: p, sigm: 1}]");
    CHECK(extra.key() == "components.sensors.extra[0].sigm");
    CHECK_THAT(extra.message(), Contains("(known keys: name, channel, sigma)"));
    const ConfigError input = error_of(
        "[]\ntest_inputs:\n  - {surface: rudder, amplitude_deg: 1, frequency_radps: 1}\n"
        "  - {surface: rudder, amplitude_deg: 1, frequency: 1}\n");
    CHECK(input.line() == 13);
    CHECK(input.key() == "test_inputs[1]");
    CHECK_THAT(input.message(), Contains("missing required key 'frequency_radps'"));
  }
  THEN("what one entry cannot check alone is checked after the read, at its key") {
    const ConfigError surface =
        error_of("[]\ntest_inputs:\n  - {surface: elevon, amplitude_deg: 1, frequency_radps: 1}\n");
    CHECK(surface.key() == "test_inputs[0].surface");
    CHECK_THAT(surface.message(), Contains("unknown surface 'elevon'"));
    const ConfigError scale = error_of(
        "[]\nwind:\n  dryden: {wind_speed_20ft_mps: 3, "
        "scale_length_m: [1, 1, 1]}\n");
    CHECK(scale.key() == "wind.dryden.scale_length_m");
    CHECK_THAT(scale.message(), Contains("goes with sigma_mps only"));
  }
}

TEST_CASE("A campaign draws the kinds whose table has at most one key it can draw") {
  std::vector<std::string> surface, sensor;
  for (const fdisim::config::DrawableKind& k : fdisim::config::drawable_fault_kinds()) {
    const std::string text = k.kind + (k.magnitude_key.empty() ? "" : "/" + k.magnitude_key) +
                             (k.sign_key.empty() ? "" : "/" + k.sign_key);
    (k.sensor ? sensor : surface).push_back(text);
  }
  // oscillating and signal take several keys and are not offered.
  CHECK(surface == std::vector<std::string>{"stuck/angle_deg", "lock_in_place", "floating",
                                            "hard_over/to", "loss_of_effectiveness/factor"});
  CHECK(sensor ==
        std::vector<std::string>{"bias/value", "drift/rate", "stuck", "hard_failure/sigma"});
}
