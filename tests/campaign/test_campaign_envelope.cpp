// SPDX-License-Identifier: MIT
// The envelope dispersions: reader (errors at file:line), draws (deterministic, within their
// ranges) and the campaigns written before them (their draws unchanged).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include "app/campaign/campaign_draw.h"
#include "app/campaign/campaign_file.h"
#include "app/campaign/diagnoser_model_error.h"
#include "config/config_error.h"
#include "config/yaml_reader.h"
#include "tests/campaign/campaign_fixture.h"

using namespace fdisim;
using fdisim::testing::TempDir;

namespace {

// A 60 s base (so that 1-3 faults fit), the tiny base otherwise.
std::string long_base_yaml() {
  std::string text = testing::tiny_base_yaml();
  text.replace(text.find("duration_s: 4"), 13, "duration_s: 60");
  return text;
}

const char* kEnvelope =
    "name: env\nbase: base.yaml\nruns: 30\nseed: 11\npurpose: tuning\n"
    "dispersions:\n"
    "  trim: {airspeed_mps: [24, 36], altitude_m: [50, 300]}\n"
    "  duration_s: [20, 40]\n"
    "  wind: {intensity: [none, light, moderate]}\n"
    "  faults_per_run: [1, 3]\n"
    "  diagnoser_model_error: {relative: 0.1, terms: [Cm.alpha, dCm, mass_kg]}\n"
    "  faults:\n"
    "    - {class: aileron-stuck, targets: [aileron1, aileron2], kind: stuck, magnitude: [1, 4],"
    " random_sign: true, start_s: [0.5, 1], duration_s: [1, 2]}\n"
    "    - {class: rudder-floating, targets: [rudder], kind: floating, start_s: 1}\n"
    "    - {class: fault-free, kind: none}\n";

campaign::Campaign load(const TempDir& dir, const std::string& campaign_text,
                        const std::string& base = long_base_yaml()) {
  dir.write("base.yaml", base);
  return campaign::load_campaign(dir.write("campaign.yaml", campaign_text));
}

config::ConfigError error_of(const std::string& campaign_text) {
  TempDir dir("envelope");
  try {
    load(dir, campaign_text);
  } catch (const config::ConfigError& e) {
    return e;
  }
  FAIL("no error for:\n" << campaign_text);
  throw;
}

// kEnvelope with one line replaced (the line starting with `prefix`).
std::string with_line(const std::string& prefix, const std::string& line) {
  std::string text = kEnvelope;
  const std::size_t at = text.find(prefix);
  REQUIRE(at != std::string::npos);
  text.replace(at, text.find('\n', at) - at, line);
  return text;
}

}  // namespace

TEST_CASE("envelope file: reads the envelope dispersions", "[campaign][envelope]") {
  TempDir dir("envelope");
  const campaign::Campaign c = load(dir, kEnvelope);
  const campaign::EnvelopeDispersion& e = c.envelope;
  REQUIRE(e.airspeed_mps);
  CHECK(e.airspeed_mps->min == 24.0);
  CHECK(e.altitude_m->max == 300.0);
  CHECK(e.duration_s->min == 20.0);
  REQUIRE(e.faults_per_run);
  CHECK(e.faults_per_run->max == 3);
  REQUIRE(e.model_error);
  CHECK(e.model_error->terms == std::vector<std::string>{"Cm.alpha", "dCm", "mass_kg"});
  CHECK(e.model_error->diagnosers == std::vector<std::string>{"smac"});
  CHECK(c.wind->intensities.front() == "none");
  CHECK(c.judgement.purpose == "tuning");
  CHECK(c.file_text.find("name: env") == 0);
}

TEST_CASE("envelope file: errors name file, line and key", "[campaign][envelope]") {
  SECTION("unknown key in trim") {
    const config::ConfigError e =
        error_of(with_line("  trim:", "  trim: {airspeed_mps: [24, 36], altitud_m: 100}"));
    CHECK(e.line() == 7);
    CHECK(std::string(e.what()).find("campaign.yaml:7:") != std::string::npos);
    CHECK(e.message().find("altitud_m") != std::string::npos);
  }
  SECTION("an end of the trim range the aircraft cannot trim at") {
    const config::ConfigError e = error_of(with_line("  trim:", "  trim: {airspeed_mps: [5, 36]}"));
    CHECK(e.line() == 7);
    CHECK(e.key() == "dispersions.trim");
    CHECK(e.message().find("the base's aircraft does not trim at 5 m/s") != std::string::npos);
  }
  SECTION("unknown model error term") {
    const config::ConfigError e = error_of(with_line(
        "  diagnoser_model_error:", "  diagnoser_model_error: {relative: 0.1, terms: [Cm.alfa]}"));
    CHECK(e.line() == 11);
    CHECK(e.message().find("found 'Cm.alfa'") != std::string::npos);
  }
  SECTION("model error for a diagnoser the base does not have") {
    const config::ConfigError e =
        error_of(with_line("  diagnoser_model_error:",
                           "  diagnoser_model_error: {relative: 0.1, diagnosers: [mmae]}"));
    CHECK(e.message().find("no diagnoser 'mmae'") != std::string::npos);
  }
  SECTION("a class that does not fit in the shortest run's windows") {
    const config::ConfigError e = error_of(with_line("  faults_per_run:", "  faults_per_run: 8"));
    CHECK(e.line() == 13);  // the aileron-stuck class: 1 + 2 s do not fit in 20 s / 8
    CHECK(e.message().find("windows of 2.5 s") != std::string::npos);
  }
  SECTION("turbulence level that does not exist") {
    const config::ConfigError e =
        error_of(with_line("  wind:", "  wind: {intensity: [none, strong]}"));
    CHECK(e.line() == 9);
  }
  SECTION("gusts switched without gusts in the base") {
    const config::ConfigError e =
        error_of(with_line("  wind:", "  wind: {intensity: [light], gust_probability: 0.5}"));
    CHECK(e.message().find("no wind.gusts") != std::string::npos);
  }
  SECTION("a purpose that is neither tuning nor validation") {
    const config::ConfigError e = error_of(with_line("purpose:", "purpose: tuned"));
    CHECK(e.line() == 5);
  }
}

TEST_CASE("envelope draws: within their ranges, the same run each time", "[campaign][envelope]") {
  TempDir dir("envelope");
  const campaign::Campaign c = load(dir, kEnvelope);
  std::set<std::string> levels;
  std::set<std::size_t> counts;
  for (int i = 0; i < 30; ++i) {
    const campaign::DrawnRun r = campaign::draw_run(c, i);
    CHECK(campaign::draw_run(c, i).scenario_yaml == r.scenario_yaml);
    const config::Scenario& s = r.scenario;
    CHECK(s.trim.airspeed_mps >= 24.0);
    CHECK(s.trim.airspeed_mps <= 36.0);
    CHECK(s.trim.altitude_m >= 50.0);
    CHECK(s.trim.altitude_m <= 300.0);
    CHECK(s.duration_ns >= 20'000'000'000);
    CHECK(s.duration_ns <= 40'000'000'000);
    CHECK(s.duration_ns % s.dt_ns == 0);
    levels.insert(
        !s.wind.dryden ? "none" : std::to_string(s.wind.dryden->wind_speed_20ft_mps.value_or(0.0)));
    counts.insert(s.faults.size());
    REQUIRE(s.faults.size() == r.fault_classes.size());
    CHECK(s.faults.size() <= 3);
    // Faults one after the other (each in its window), every one within the run.
    for (std::size_t f = 0; f < s.faults.size(); ++f) {
      CHECK(s.faults[f].start_ns < s.duration_ns);
      if (f > 0) CHECK(s.faults[f].start_ns >= s.faults[f - 1].end_ns);
      if (r.fault_classes[f] == "aileron-stuck") {
        CHECK(std::abs(s.faults[f].surface_fault.angle_rad) >= 1.0 * config::kDegToRad - 1e-12);
        CHECK(std::abs(s.faults[f].surface_fault.angle_rad) <= 4.0 * config::kDegToRad + 1e-12);
        CHECK(s.faults[f].end_ns - s.faults[f].start_ns >= 1'000'000'000 - 1'000'000);
        CHECK(s.faults[f].end_ns - s.faults[f].start_ns <= 2'000'000'000 + 1'000'000);
      }
    }
    // The diagnoser's own model is dispersed within 10 %; the plant's truth is not.
    REQUIRE(s.diagnosers.size() == 1);
    REQUIRE(s.diagnosers[0].has_aircraft);
    const model::AircraftParams& own = s.diagnosers[0].aircraft;
    CHECK(s.aircraft.Cm.alpha == c.base.aircraft.Cm.alpha);
    CHECK(s.aircraft.mass_kg == c.base.aircraft.mass_kg);
    CHECK(std::abs(own.Cm.alpha / c.base.aircraft.Cm.alpha - 1.0) <= 0.1 + 1e-9);
    CHECK(std::abs(own.mass_kg / c.base.aircraft.mass_kg - 1.0) <= 0.1 + 1e-9);
    CHECK(own.Cm.q_hat == c.base.aircraft.Cm.q_hat);  // not named: untouched
    for (std::size_t k = 0; k < own.surfaces.size(); ++k) {
      const double truth = c.base.aircraft.surfaces[k].dCm;
      if (truth == 0.0) continue;  // the rudder: zero stays zero
      CHECK(std::abs(own.surfaces[k].dCm / truth - 1.0) <= 0.1 + 1e-9);
    }
    CHECK(config::to_yaml(config::load_scenario_text(r.scenario_yaml, c.base.source_path)) ==
          r.scenario_yaml);
  }
  CHECK(levels.size() == 3);
  CHECK(counts.size() >= 3);  // 0 (all windows fault-free) .. 3 faults
}

TEST_CASE("envelope draws: the dispersions added leave the existing draws as they were",
          "[campaign][envelope]") {
  // Runs 0-5 of the tiny campaign as fdisim drew them before the envelope dispersions existed
  // (main at afe46fe): scenario seed, class, fault, turbulence.
  TempDir dir("envelope");
  const campaign::Campaign c = campaign::load_campaign(testing::write_tiny_campaign(dir, 6));
  struct Golden {
    std::uint64_t seed;
    const char* fault_class;
    const char* fault;  // fault_yaml text; "" for none
    double w20;
  };
  const Golden golden[] = {
      {5033456171787335, "aileron-stuck", "surface: aileron2, angle -3.2159, start 1.581", 7.7},
      {8227575624818740, "fault-free", "", 7.7},
      {925329833441093, "gyro-bias", "sensor: q, value 6.4868, start 1.5, end 2.601", 7.7},
      {921412739387319, "fault-free", "", 15.4},
      {6870622950457922, "fault-free", "", 7.7},
      {8632923942522487, "fault-free", "", 15.4},
  };
  for (int i = 0; i < 6; ++i) {
    const campaign::DrawnRun r = campaign::draw_run(c, i);
    INFO("run " << i);
    CHECK(r.scenario.seed == golden[i].seed);
    CHECK(r.fault_class == golden[i].fault_class);
    REQUIRE(r.scenario.wind.dryden);
    CHECK(r.scenario.wind.dryden->wind_speed_20ft_mps == golden[i].w20);
    if (std::string(golden[i].fault).empty()) {
      CHECK(r.scenario.faults.empty());
    } else {
      REQUIRE(r.scenario.faults.size() == 1);
      const config::FaultSpec& f = r.scenario.faults[0];
      if (i == 0) {
        CHECK(f.surface == "aileron2");
        CHECK(f.surface_fault.angle_rad == Approx(-3.2159 * config::kDegToRad).epsilon(1e-12));
        CHECK(f.start_ns == 1'581'000'000);
      } else {
        CHECK(f.sensor == "q");
        CHECK(f.sensor_fault.value == Approx(6.4868 * config::kDegToRad).epsilon(1e-12));
        CHECK(f.start_ns == 1'500'000'000);
        CHECK(f.end_ns == 2'601'000'000);
      }
    }
  }
  // Envelope dispersions added draw from streams of their own: seed, class and fault stay.
  TempDir dir2("envelope");
  dir2.write("base.yaml", testing::tiny_base_yaml());
  const campaign::Campaign with_trim = campaign::load_campaign(dir2.write(
      "campaign.yaml", testing::tiny_campaign_yaml(6,
                                                   "  trim: {airspeed_mps: [25, 35]}\n"
                                                   "  diagnoser_model_error: {relative: 0.05}\n")));
  for (int i = 0; i < 6; ++i) {
    const campaign::DrawnRun a = campaign::draw_run(c, i);
    const campaign::DrawnRun b = campaign::draw_run(with_trim, i);
    CHECK(b.scenario.seed == a.scenario.seed);
    CHECK(b.fault_class == a.fault_class);
    CHECK(b.scenario.wind.dryden.has_value() == a.scenario.wind.dryden.has_value());
    if (a.scenario.wind.dryden && b.scenario.wind.dryden) {
      CHECK(b.scenario.wind.dryden->wind_speed_20ft_mps ==
            a.scenario.wind.dryden->wind_speed_20ft_mps);
    }
    REQUIRE(b.scenario.faults.size() == a.scenario.faults.size());
    for (std::size_t f = 0; f < a.scenario.faults.size(); ++f) {
      CHECK(b.scenario.faults[f].start_ns == a.scenario.faults[f].start_ns);
      CHECK(b.scenario.faults[f].surface_fault.angle_rad ==
            a.scenario.faults[f].surface_fault.angle_rad);
    }
    CHECK(b.scenario.trim.airspeed_mps != a.scenario.trim.airspeed_mps);
  }
}

TEST_CASE("model error: scales the named terms only, each with its own factor",
          "[campaign][envelope]") {
  model::AircraftParams a;
  a.mass_kg = 10.0;
  a.Cm.alpha = -1.0;
  a.Cl.p_hat = -0.5;
  model::SurfaceParams s;
  s.dCm = 0.2;
  a.surfaces = {s, s};
  double next = 1.0;
  const model::AircraftParams b =
      campaign::with_model_error(a, {"Cm.alpha", "dCm"}, [&] { return next += 0.1; });
  CHECK(b.Cm.alpha == Approx(-1.1));
  CHECK(b.surfaces[0].dCm == Approx(0.2 * 1.2));
  CHECK(b.surfaces[1].dCm == Approx(0.2 * 1.3));
  CHECK(b.Cl.p_hat == -0.5);
  CHECK(b.mass_kg == 10.0);
  CHECK_THROWS_AS(campaign::with_model_error(a, {"Cx.alpha"}, [] { return 1.0; }),
                  std::invalid_argument);
  CHECK(campaign::model_error_terms().size() == 1 + 6 * 13 + 6);
}

TEST_CASE("held-out discipline: a validation campaign's tuning campaigns are checked",
          "[campaign][envelope]") {
  TempDir dir("envelope");
  const std::string validation =
      with_line("purpose:", "purpose: validation\nheld_out_from: [tuning.yaml]");
  const auto error = [&]() -> std::string {
    try {
      (void)load(dir, validation);
    } catch (const config::ConfigError& e) {
      CHECK(e.line() == 6);
      return e.message();
    }
    return "";
  };
  dir.write("tuning.yaml", "name: t\npurpose: tuning\nseed: 12\n");
  CHECK(error().empty());
  CHECK(load(dir, validation).judgement.held_out_from == std::vector<std::string>{"tuning.yaml"});
  dir.write("tuning.yaml", "name: t\npurpose: tuning\nseed: 11\n");
  CHECK(error().find("has this campaign's seed 11") != std::string::npos);
  dir.write("tuning.yaml", "name: t\npurpose: validation\nseed: 12\n");
  CHECK(error().find("is not a tuning campaign") != std::string::npos);
  // Only a validation campaign is held out from others.
  const config::ConfigError e = error_of(with_line("purpose:", "held_out_from: [tuning.yaml]"));
  CHECK(e.message().find("goes with purpose: validation") != std::string::npos);
}

TEST_CASE("envelope draws: the base's gusts kept in a share of the runs", "[campaign][envelope]") {
  TempDir dir("envelope");
  std::string base = testing::tiny_base_yaml();
  const std::string dryden = "  dryden: {intensity: light}\n";
  base.replace(base.find(dryden), dryden.size(),
               dryden + "  gusts:\n    - {amplitude_mps: [0, 0, 3], start_s: 1}\n");
  const campaign::Campaign c = load(dir,
                                    "name: g\nbase: base.yaml\nruns: 40\nseed: 3\ndispersions:\n"
                                    "  wind: {intensity: [none, light], gust_probability: 0.5}\n"
                                    "  faults:\n    - {class: fault-free, kind: none}\n",
                                    base);
  int with_gust = 0;
  std::set<bool> turbulence;
  for (int i = 0; i < 40; ++i) {
    const config::Scenario s = campaign::draw_run(c, i).scenario;
    with_gust += s.wind.gusts.empty() ? 0 : 1;
    turbulence.insert(s.wind.dryden.has_value());
    CHECK(s.wind.enabled);
  }
  CHECK(with_gust > 5);
  CHECK(with_gust < 35);
  CHECK(turbulence.size() == 2);
}

// Issue 23: failures that stay (`persistent: true`): each lasts to the run's end, none
// repeats a target already failed, and a window whose class has no target left stays empty.
TEST_CASE("envelope draws: persistent failures last to the end on distinct targets",
          "[campaign][envelope]") {
  TempDir dir("envelope");
  const std::string text =
      "name: persist\nbase: base.yaml\nruns: 30\nseed: 11\n"
      "dispersions:\n"
      "  faults_per_run: [1, 3]\n"
      "  faults:\n"
      "    - {class: lock, targets: [aileron1, aileron2], kind: lock_in_place, start_s: [1, 5],"
      " persistent: true}\n"
      "    - {class: stuck, targets: [aileron1, aileron2], kind: stuck, magnitude: [1, 3],"
      " random_sign: true, start_s: [1, 5], persistent: true}\n";
  const campaign::Campaign c = load(dir, text);
  REQUIRE(c.classes[0].persistent);
  bool three_windows_two_faults = false;
  for (int i = 0; i < 30; ++i) {
    const config::Scenario& s = campaign::draw_run(c, i).scenario;
    CHECK(s.faults.size() <= 2);  // two targets
    std::set<std::string> targets;
    for (const config::FaultSpec& f : s.faults) {
      CHECK(f.end_ns == config::kNever);
      CHECK(targets.insert(f.surface).second);
    }
    for (std::size_t f = 1; f < s.faults.size(); ++f) {
      CHECK(s.faults[f].start_ns > s.faults[f - 1].start_ns);
    }
    three_windows_two_faults = three_windows_two_faults || s.faults.size() == 2;
  }
  CHECK(three_windows_two_faults);
  const config::ConfigError e = error_of(
      with_line("    - {class: rudder-floating",
                "    - {class: rudder-floating, targets: [rudder], kind: floating, start_s: 1, "
                "duration_s: 1, persistent: true}"));
  CHECK_THAT(e.what(), Catch::Contains("a persistent failure has no duration_s"));
}
