// SPDX-License-Identifier: MIT
// Swapping diagnosers in one process (`fdisim run`): scheduled changes, their record and
// replay, a passive swap that leaves the aircraft untouched, and the refusals of bad input.
#include <catch2/catch.hpp>

#include <cstring>
#include <fstream>

#include "app/harness/harness.h"
#include "config/config_error.h"
#include "config/scenario.h"
#include "tests/support/temp_dir.h"

using namespace fdisim;

namespace {

const std::string kSwap = std::string(FDISIM_SOURCE_DIR) + "/deploy/scenarios/swap-smac-emmae.yaml";

std::vector<double> steps_of(const harness::Result& r, const std::string& csv) {
  return r.signals.at(csv).column("step");
}

// Bit-identical tables (NaN signals compare equal to themselves).
bool same(const harness::Table& a, const harness::Table& b) {
  if (a.columns != b.columns || a.rows.size() != b.rows.size()) return false;
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    if (a.rows[i].size() != b.rows[i].size()) return false;
    if (std::memcmp(a.rows[i].data(), b.rows[i].data(), a.rows[i].size() * sizeof(double)) != 0)
      return false;
  }
  return true;
}

config::DiagnoserChangeSpec change(const std::string& action, const std::string& name,
                                   std::int64_t step) {
  return config::DiagnoserChangeSpec{action, name, step};
}

}  // namespace

TEST_CASE(
    "scheduled swap: rows only while present, the switch at the recorded step, replay identical") {
  const harness::Result r = harness::run_scenario(kSwap);
  // at_s 8, 12, 24 at 200 Hz, the diagnosers at 50 Hz (divider 4): steps 1600, 2400, 4800.
  REQUIRE(r.run.diagnoser_changes.size() == 3);
  CHECK(r.run.diagnoser_changes[0].step == 1600);
  CHECK(r.run.diagnoser_changes[1].step == 2400);
  CHECK(r.run.diagnoser_changes[2].step == 4800);
  const std::vector<double> emmae = steps_of(r, "diagnosis_emmae");
  REQUIRE_FALSE(emmae.empty());
  CHECK(emmae.front() == 1600);  // joins from its initial state at its step, absent before
  CHECK(emmae.back() == 6000);
  CHECK(emmae.size() == (6000 - 1600) / 4 + 1);
  const std::vector<double> smac = steps_of(r, "diagnosis_smac");
  CHECK(smac.front() == 0);
  CHECK(smac.size() == 6000 / 4 + 1);
  CHECK_THAT(r.summary_json, Catch::Contains("\"present_s\""));

  // The resolved scenario holds the schedule at its steps: it replays to the same fingerprint.
  const std::string resolved = config::to_yaml(r.scenario);
  CHECK_THAT(resolved, Catch::Contains("at_step: 2400"));
  testing::TempDir dir("swap-replay");
  const harness::Result replay = harness::run_scenario(dir.write("scenario.yaml", resolved));
  CHECK(replay.run.fingerprint == r.run.fingerprint);
  CHECK(replay.run.run_id == r.run.run_id);
  CHECK(same(replay.signals.at("diagnosis_emmae"), r.signals.at("diagnosis_emmae")));
}

TEST_CASE("a passive swap (shadow diagnosers, no reconfiguration) leaves the plant bit-identical") {
  config::Scenario base = config::load_scenario(kSwap);
  base.diagnoser_changes.clear();
  const char* plant_csvs[] = {"aircraft_state", "surface_deflections", "actuator_commands",
                              "sensor_readings"};
  auto check_plant = [&](const harness::Result& x, const harness::Result& y) {
    for (const char* csv : plant_csvs) {
      INFO(csv);
      CHECK(same(x.signals.at(csv), y.signals.at(csv)));
    }
  };
  // SMAC-FDI active; EMMAE a shadow that joins at 4 s and leaves at 20 s, or runs throughout.
  config::Scenario smac_alone = base;
  smac_alone.diagnosers.erase(smac_alone.diagnosers.begin() + 1);
  config::Scenario smac_passive = base;
  smac_passive.diagnoser_changes = {change("add", "emmae", 800), change("remove", "emmae", 4000)};
  const harness::Result a = harness::run(smac_alone);
  const harness::Result p = harness::run(smac_passive);
  const harness::Result s = harness::run(base);
  check_plant(p, a);
  check_plant(s, a);
  CHECK(same(p.signals.at("diagnosis_smac"), a.signals.at("diagnosis_smac")));
  CHECK(steps_of(p, "diagnosis_emmae").front() == 800);
  CHECK(steps_of(p, "diagnosis_emmae").back() == 3996);

  // EMMAE active; SMAC-FDI, which excites, a shadow: its test signal must not reach the plant.
  config::Scenario emmae_alone = base;
  emmae_alone.diagnosers.erase(emmae_alone.diagnosers.begin());
  emmae_alone.active_diagnoser.clear();
  config::Scenario smac_shadow = base;
  smac_shadow.active_diagnoser = "emmae";
  config::Scenario smac_shadow_late = smac_shadow;
  smac_shadow_late.diagnoser_changes = {change("add", "smac", 800), change("remove", "smac", 5200)};
  const harness::Result e = harness::run(emmae_alone);
  check_plant(harness::run(smac_shadow), e);
  check_plant(harness::run(smac_shadow_late), e);

  // Not passive: with SMAC-FDI active its excitation reaches the aircraft (after the fault,
  // at about 22 s), so the trajectory differs from EMMAE's alone (the checks above can fail).
  CHECK_FALSE(same(s.signals.at("surface_deflections"), e.signals.at("surface_deflections")));
}

TEST_CASE("bad diagnoser changes are refused at load time with file, line and what is wrong") {
  testing::TempDir dir("swap-bad");
  const std::string head =
      std::string("name: bad\naircraft: ") + FDISIM_SOURCE_DIR +
      "/deploy/aircraft/smac-fdi.yaml\nduration_s: 10\nbase_rate_hz: 200\nseed: 1\n"
      "components: {plant: {}, sensors: {}, autopilot: {}}\n"
      "diagnosers:\n"
      "  - {name: smac, kind: smac_fdi, rate_hz: 50}\n"
      "  - {name: emmae, kind: emmae, rate_hz: 50, params: {actuators: [aileron1]}}\n";
  auto refused = [&](const std::string& tail, const std::string& words) {
    INFO(tail);
    const std::string path = dir.write("bad.yaml", head + tail);
    try {
      config::load_scenario(path);
      FAIL("accepted");
    } catch (const config::ConfigError& e) {
      CHECK_THAT(e.what(), Catch::Contains(words));
      CHECK_THAT(e.what(), Catch::Contains("bad.yaml:1"));  // file:line (lines 10-13)
    }
  };
  refused("diagnoser_changes:\n  - {at_s: 1, add: sfdi}\n", "unknown diagnoser 'sfdi'");
  refused("diagnoser_changes:\n  - {at_s: 1, remove: emmae}\n  - {at_s: 2, activate: emmae}\n",
          "not present");
  refused(
      "diagnoser_changes:\n  - {at_s: 1, add: emmae}\n  - {at_s: 2, remove: emmae}\n"
      "  - {at_s: 3, activate: emmae}\n",
      "removed");
  refused("diagnoser_changes:\n  - {at_s: 1, remove: smac}\n", "active diagnoser");
  refused("diagnoser_changes:\n  - {at_s: 1, add: emmae, remove: smac}\n", "exactly one of add");
  refused("diagnoser_changes:\n  - {at_s: 11, add: emmae}\n", "after the run's last step");
  refused("diagnoser_changes:\n  - {at_step: 5, add: emmae}\n", "multiple of its rate divider");
  refused("active_diagnoser: sfdi\n", "unknown diagnoser 'sfdi'");
  refused("active_diagnoser: emmae\ndiagnoser_changes:\n  - {at_s: 1, add: emmae}\n",
          "not present at step 0");
}

TEST_CASE("a change at_s is rounded up to the diagnoser's next step") {
  config::Scenario s = config::load_scenario(kSwap);
  // 8 s -> base step 1600 (a multiple of 4); 8.001 s -> ceil(1600.2) = 1601 -> 1604.
  testing::TempDir dir("swap-round");
  std::string text = config::to_yaml(s);
  const auto at = text.find("at_step: 1600");
  REQUIRE(at != std::string::npos);
  text.replace(at, std::string("at_step: 1600").size(), "at_s: 8.001");
  const config::Scenario r = config::load_scenario(dir.write("s.yaml", text));
  CHECK(r.diagnoser_changes.front().step == 1604);
}

TEST_CASE(
    "reconfiguration: the autopilot leaves the isolated elevator at trim and holds altitude "
    "better") {
  const std::string dir = std::string(FDISIM_SOURCE_DIR) + "/deploy/scenarios/";
  const harness::Result off = harness::run_scenario(dir + "swap-reconfigure-off.yaml");
  const harness::Result on = harness::run_scenario(dir + "swap-reconfigure-on.yaml");
  REQUIRE(on.run.diagnosers.at(0).scorer.scores().at(0).isolated_as == "elevator1");
  const std::int64_t isolated_ns =
      10'000'000'000 + *on.run.diagnosers[0].scorer.scores()[0].isolation_delay_ns;
  const std::vector<double> t = on.signals.at("actuator_commands").column("t_s");
  const std::vector<double> e1 = on.signals.at("actuator_commands").column("elevator1_cmd_rad");
  const std::vector<double> e1_off =
      off.signals.at("actuator_commands").column("elevator1_cmd_rad");
  const double trim = on.run.trim.deflection_rad[2];
  // From the step after the isolation on (previous-step edge), elevator1 is commanded to trim.
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] * 1e9 > static_cast<double>(isolated_ns) + 10e6) {
      REQUIRE(e1[i] == trim);
    } else if (t[i] < 10.0) {
      REQUIRE(e1[i] == e1_off[i]);  // identical until the fault
    }
  }
  // Measured (README "Swapping diagnosers"): rms altitude error after 20 s 0.232 m -> 0.115 m.
  CHECK(on.run.metrics.rms_altitude_error_m() < 0.7 * off.run.metrics.rms_altitude_error_m());
}
