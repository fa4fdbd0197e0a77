// SPDX-License-Identifier: MIT
// Cells and criteria judged on a small hand-made database; the worst run exported and flown.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "app/campaign/campaign_criteria.h"
#include "app/campaign/campaign_db.h"
#include "app/campaign/campaign_report.h"
#include "app/campaign/campaign_runner.h"
#include "app/campaign/envelope_heat_maps.h"
#include "app/campaign/envelope_report.h"
#include "app/run/simulation.h"
#include "config/config_error.h"
#include "config/scenario.h"
#include "runtime/run_fingerprint.h"
#include "tests/campaign/campaign_fixture.h"

using namespace fdisim;
using fdisim::testing::TempDir;

namespace {

std::string point_yaml(double airspeed_mps, const std::string& dryden) {
  return "initial: {trim: {airspeed_mps: " + std::to_string(airspeed_mps) +
         ", altitude_m: 100}}\nduration_s: 60\nfaults: [{}]\n" +
         (dryden.empty() ? "" : "wind: {dryden: {" + dryden + "}}\n");
}

campaign::RunRow run_row(int index, const std::string& yaml) {
  campaign::RunRow r;
  r.index = index;
  r.seed = 100 + static_cast<std::uint64_t>(index);
  r.fault_class = "stuck";
  r.status = "ok";
  r.scenario_yaml = yaml;
  r.fingerprint = "0000000000000000";
  return r;
}

campaign::ResultRow fault_row(int run, std::optional<double> detection_s,
                              const std::string& isolated_as, std::optional<double> isolation_s) {
  campaign::ResultRow r;
  r.run = run;
  r.diagnoser = "smac";
  r.kind = "smac_fdi";
  r.fault_class = "stuck";
  r.fault_kind = "stuck";
  r.target = "aileron1";
  r.start_s = 10.0;
  r.can_isolate = true;
  r.detected = detection_s.has_value();
  r.detection_delay_s = detection_s;
  r.isolated_as = isolated_as;
  r.isolation_correct = isolated_as == "aileron1";
  r.isolation_delay_s = isolation_s;
  if (r.isolation_correct) r.correct_isolation_delay_s = isolation_s;
  return r;
}

const char* kJudgement =
    "purpose: validation\n"
    "cells:\n"
    "  by: [airspeed_mps, turbulence]\n"
    "  airspeed_mps: [24, 30, 36]\n"
    "criteria:\n"
    "  - {class: all, max_false_alarms_per_hour: 0.5, min_correct_isolation_rate: 0.5,\n"
    "     max_misisolations: 0, p50_detection_s: 1}\n";

config::ConfigError judgement_error(const std::string& text) {
  try {
    (void)campaign::judgement_of_text(text, "c.yaml");
  } catch (const config::ConfigError& e) {
    return e;
  }
  FAIL("no error for:\n" << text);
  throw;
}

}  // namespace

TEST_CASE("criteria: judged per cell with the figure and the worst run", "[campaign][criteria]") {
  TempDir dir("criteria");
  campaign::Database db((dir.path / "h.sqlite").string());
  db.bind_campaign({"h", "0123456789abcdef", "base.yaml", 4, 5, "c.yaml", kJudgement});
  const std::string calm = point_yaml(25, "");
  const std::string light = point_yaml(33, "wind_speed_20ft_mps: 7.7");
  db.write_run(run_row(0, calm), {fault_row(0, 0.5, "aileron1", 2.0)}, {{0, "smac", 0, 3600, 0}});
  db.write_run(run_row(1, calm), {fault_row(1, 0.8, "aileron2", 1.5)}, {{1, "smac", 2, 3600, 9}});
  db.write_run(run_row(2, light), {fault_row(2, std::nullopt, "", std::nullopt)},
               {{2, "smac", 0, 1800, 0}});
  db.write_run(run_row(3, light), {fault_row(3, 0.2, "aileron1", 1.0)}, {{3, "smac", 1, 1800, 4}});

  const std::optional<campaign::CampaignRow> row = db.campaign();
  REQUIRE(row);
  CHECK(row->file_text == kJudgement);  // kept: the report judges without the file
  const campaign::Judgement j = campaign::judgement_of_text(row->file_text, row->file_path);
  CHECK(j.purpose == "validation");
  REQUIRE(j.criteria.size() == 4);
  const campaign::Judged judged = campaign::judge(j, db.runs(), db.results(), db.false_alarms());
  REQUIRE(judged.cells.size() == 2);
  CHECK(judged.cells[0] == "airspeed_mps=24..30,turbulence=none");
  CHECK(judged.cells[1] == "airspeed_mps=30..36,turbulence=light");
  REQUIRE(judged.verdicts.size() == 8);
  const auto verdict = [&](int cell, const std::string& key) -> const campaign::Verdict& {
    for (const campaign::Verdict& v : judged.verdicts) {
      if (v.cell == judged.cells[cell] && v.criterion.key == key) return v;
    }
    FAIL("no verdict " << key);
    throw;
  };
  // Calm cell: 2 false alarms in 2 h, one misisolation (run 1).
  CHECK(*verdict(0, "max_false_alarms_per_hour").figure == Approx(1.0));
  CHECK_FALSE(verdict(0, "max_false_alarms_per_hour").pass);
  CHECK(verdict(0, "max_false_alarms_per_hour").worst_run == 1);
  CHECK(verdict(0, "max_false_alarms_per_hour").worst_seed == 101);
  CHECK(*verdict(0, "min_correct_isolation_rate").figure == Approx(0.5));
  CHECK(verdict(0, "min_correct_isolation_rate").pass);
  CHECK(verdict(0, "min_correct_isolation_rate").worst_run == 1);
  CHECK(*verdict(0, "max_misisolations").figure == 1.0);
  CHECK_FALSE(verdict(0, "max_misisolations").pass);
  CHECK(*verdict(0, "p50_detection_s").figure == Approx(0.5));
  CHECK(verdict(0, "p50_detection_s").pass);
  CHECK(verdict(0, "p50_detection_s").worst_run == 1);
  // Light cell: a missed fault counts as never detected, and is the worst run.
  CHECK(*verdict(1, "p50_detection_s").figure == Approx(0.2));
  CHECK(verdict(1, "p50_detection_s").worst_run == 2);
  CHECK(verdict(1, "p50_detection_s").figure_text.find("1 never") != std::string::npos);
  CHECK(verdict(1, "min_correct_isolation_rate").worst_run == 2);
  CHECK(verdict(1, "max_misisolations").pass);
  CHECK(verdict(1, "max_misisolations").worst_run == -1);
  CHECK(*verdict(1, "max_false_alarms_per_hour").figure == Approx(1.0));  // 1 in 2 x 0.5 h

  // The report names the cell by id; export picks its first failed criterion.
  CHECK(campaign::find_cell(judged, "c2") == judged.cells[1]);
  CHECK(campaign::worst_verdict(judged, "c1", "").criterion.key == "max_false_alarms_per_hour");
  CHECK(campaign::worst_verdict(judged, judged.cells[1], "p50_detection_s").worst_run == 2);
  CHECK_THROWS_AS(campaign::find_cell(judged, "c9"), std::invalid_argument);
  const std::string md = campaign::envelope_markdown(*row, j, judged, db.runs());
  CHECK(md.find("purpose: **validation**") != std::string::npos);
  CHECK(md.find("seed 5") != std::string::npos);
  CHECK(md.find("runs 0..3") != std::string::npos);
  CHECK(md.find("| c1 | airspeed_mps=24..30,turbulence=none | smac | max_misisolations | all | "
                "<= 0 | 1 of 2 | **FAIL** | run 1 (seed 101) |") != std::string::npos);

  // Heat maps: one per diagnoser and criterion, a tile per cell with its short figure.
  CHECK(campaign::short_figure(verdict(0, "max_false_alarms_per_hour")) == "1.0 /h");
  CHECK(campaign::short_figure(verdict(0, "min_correct_isolation_rate")) == "50%");
  CHECK(campaign::short_figure(verdict(1, "p50_detection_s")) == "0.20 s");
  const std::vector<std::string> pngs = campaign::write_heat_maps(j, judged, dir.path.string());
  REQUIRE(pngs.size() == 4);
  CHECK(pngs[0] == "envelope-smac-max_false_alarms_per_hour.png");
  for (const std::string& png : pngs) CHECK(std::filesystem::file_size(dir.path / png) > 1000);
}

TEST_CASE("criteria: limits per turbulence level judge only the runs of those levels",
          "[campaign][criteria]") {
  // Cells by airspeed alone: each holds a calm and a light run; the still-air limit (0 /h)
  // must see the calm run's alarms only, the light one (1 /h) the light run's.
  const std::string text =
      "cells: {by: [airspeed_mps], airspeed_mps: [24, 36]}\n"
      "criteria:\n"
      "  - {class: all, turbulence: [none], max_false_alarms_per_hour: 0}\n"
      "  - {class: all, turbulence: [light, moderate], max_false_alarms_per_hour: 1}\n"
      "  - {class: all, turbulence: [severe], min_detection_rate: 0.9}\n";
  const campaign::Judgement j = campaign::judgement_of_text(text, "c.yaml");
  REQUIRE(j.criteria.size() == 3);
  CHECK(campaign::scope_label(j.criteria[0]) == "all in none");
  CHECK(campaign::scope_label(j.criteria[1]) == "all in light/moderate");
  std::vector<campaign::RunRow> runs{run_row(0, point_yaml(25, "")),
                                     run_row(1, point_yaml(26, "wind_speed_20ft_mps: 7.7"))};
  const std::vector<campaign::ResultRow> results{fault_row(0, 0.5, "aileron1", 2.0),
                                                 fault_row(1, 0.5, "aileron1", 2.0)};
  // Calm: no alarm in 1 h. Light: one alarm in 1 h.
  const std::vector<campaign::FalseAlarmRow> alarms{{0, "smac", 0, 3600, 0},
                                                    {1, "smac", 1, 3600, 5}};
  const campaign::Judged judged = campaign::judge(j, runs, results, alarms);
  REQUIRE(judged.cells.size() == 1);
  // The severe-only criterion has no run of its level here: no verdict at all, not "no data".
  REQUIRE(judged.verdicts.size() == 2);
  CHECK(*judged.verdicts[0].figure == Approx(0.0));
  CHECK(judged.verdicts[0].pass);
  CHECK(*judged.verdicts[1].figure == Approx(1.0));
  CHECK(judged.verdicts[1].pass);
  CHECK(judged.verdicts[1].worst_run == 1);
  CHECK_THAT(
      judgement_error("criteria:\n  - {turbulence: [stormy], min_detection_rate: 1}\n").what(),
      Catch::Contains("c.yaml:2:") && Catch::Contains("stormy"));
}

TEST_CASE("criteria: the share of fault-free flight in alarm", "[campaign][criteria]") {
  const campaign::Judgement j =
      campaign::judgement_of_text("criteria:\n  - {class: all, max_alarm_share: 0.01}\n", "c.yaml");
  std::vector<campaign::RunRow> runs{run_row(0, point_yaml(25, "")),
                                     run_row(1, point_yaml(26, ""))};
  // 18 s and 72 s of alarm in an hour each: 1.25 % over both, run 1 the worst.
  const std::vector<campaign::FalseAlarmRow> alarms{{0, "smac", 1, 3600, 18},
                                                    {1, "smac", 1, 3600, 72}};
  const campaign::Judged judged = campaign::judge(j, runs, {}, alarms);
  REQUIRE(judged.verdicts.size() == 1);
  const campaign::Verdict& v = judged.verdicts[0];
  CHECK(*v.figure == Approx(0.0125));
  CHECK_FALSE(v.pass);
  CHECK(v.worst_run == 1);
  CHECK(v.figure_text == "1.2% (90 s in 2.00 h)");
  CHECK(campaign::short_figure(v) == "1.2%");
  CHECK_THAT(judgement_error("criteria:\n  - {max_alarm_share: 2}\n").what(),
             Catch::Contains("c.yaml:2:"));
}

TEST_CASE("criteria: cell labels and bins", "[campaign][criteria]") {
  const std::vector<campaign::CellAxis> axes{{"airspeed_mps", {24, 28, 32}}, {"faults", {}}};
  campaign::RunPoint p;
  p.faults = 2;
  p.airspeed_mps = 23.0;
  CHECK(campaign::cell_label(axes, p) == "airspeed_mps=<24,faults=2");
  p.airspeed_mps = 28.0;
  CHECK(campaign::cell_label(axes, p) == "airspeed_mps=28..32,faults=2");
  p.airspeed_mps = 32.0;  // the last bin includes its end
  CHECK(campaign::cell_label(axes, p) == "airspeed_mps=28..32,faults=2");
  p.airspeed_mps = 32.5;
  CHECK(campaign::cell_label(axes, p) == "airspeed_mps=>32,faults=2");
  CHECK(campaign::cell_label({}, p) == "all");
  CHECK(campaign::run_point(point_yaml(25, "")).turbulence == "none");
  CHECK(campaign::run_point(point_yaml(25, "wind_speed_20ft_mps: 15.4")).turbulence == "moderate");
  CHECK(campaign::run_point(point_yaml(25, "wind_speed_20ft_mps: 10")).turbulence == "W20=10");
}

TEST_CASE("criteria: reader errors name file, line and key", "[campaign][criteria]") {
  SECTION("unknown criterion") {
    const config::ConfigError e =
        judgement_error("criteria:\n  - {class: all, max_false_alarm_per_hour: 1}\n");
    CHECK(e.line() == 2);
    CHECK(std::string(e.what()).find("c.yaml:2:") != std::string::npos);
    CHECK(e.message().find("max_false_alarm_per_hour") != std::string::npos);
  }
  SECTION("a misspelt delay percentile") {
    const config::ConfigError e =
        judgement_error("criteria:\n  - {class: all, p95_isolaton_s: 1}\n");
    CHECK(e.line() == 2);
    CHECK(e.message().find("expected a delay percentile") != std::string::npos);
  }
  SECTION("an entry without a criterion") {
    const config::ConfigError e = judgement_error("criteria:\n  - {class: all}\n");
    CHECK(e.message().find("expected at least one criterion") != std::string::npos);
  }
  SECTION("a rate above 1") {
    const config::ConfigError e = judgement_error("criteria:\n  - {min_detection_rate: 95}\n");
    CHECK(e.line() == 2);
  }
  SECTION("a numeric axis without edges") {
    const config::ConfigError e = judgement_error("cells:\n  by: [airspeed_mps]\n");
    CHECK(e.line() == 2);
    CHECK(e.message().find("needs its bin edges") != std::string::npos);
  }
  SECTION("an unknown axis") {
    const config::ConfigError e = judgement_error("cells:\n  by: [speed]\n");
    CHECK(e.message().find("found 'speed'") != std::string::npos);
  }
  SECTION("edges that do not ascend") {
    const config::ConfigError e =
        judgement_error("cells:\n  by: [altitude_m]\n  altitude_m: [100, 50]\n");
    CHECK(e.line() == 3);
  }
}

TEST_CASE("criteria: the worst run exported flies the same run", "[campaign][criteria]") {
  TempDir dir("criteria");
  const std::string path = testing::write_tiny_campaign(
      dir, 2, "",
      "cells: {by: [turbulence]}\ncriteria:\n  - {class: all, p50_detection_s: 0.001}\n");
  const campaign::Campaign c = campaign::load_campaign(path);
  campaign::Database db((dir.path / "c.sqlite").string());
  campaign::RunnerOptions options;
  options.jobs = 1;
  REQUIRE(campaign::run_campaign(c, db, options).failed == 0);
  const std::vector<campaign::RunRow> runs = db.runs();
  const campaign::Judgement j = campaign::judgement_of_text(db.campaign()->file_text, path);
  const campaign::Judged judged = campaign::judge(j, runs, db.results(), db.false_alarms());
  const campaign::Verdict* exported = nullptr;
  for (const std::string& cell : judged.cells) {
    try {
      exported = &campaign::worst_verdict(judged, cell, "");
      break;
    } catch (const std::invalid_argument&) {
    }
  }
  REQUIRE(exported);
  const std::string out = (dir.path / "worst.yaml").string();
  campaign::export_run(runs, exported->worst_run, out);
  const config::Scenario s = config::load_scenario(out);
  const campaign::RunRow& stored = runs.at(static_cast<std::size_t>(exported->worst_run));
  CHECK(config::to_yaml(s) == stored.scenario_yaml);
  CHECK(runtime::to_hex(run_in_process(s, RunOptions{}).fingerprint) == stored.fingerprint);

  // A scenario that does not read from the target folder is refused, nothing written.
  std::vector<campaign::RunRow> bad = runs;
  bad[0].scenario_yaml = "name: x\naircraft: ../nowhere.yaml\n";
  const std::string refused = (dir.path / "refused.yaml").string();
  CHECK_THROWS_AS(campaign::export_run(bad, 0, refused), std::invalid_argument);
  CHECK_FALSE(std::filesystem::exists(refused));
}

TEST_CASE("report: several-fault runs count each fault in its own class", "[campaign][criteria]") {
  TempDir dir("criteria");
  campaign::Database db((dir.path / "m.sqlite").string());
  db.bind_campaign({"m", "0123456789abcdef", "base.yaml", 1, 5, "", ""});
  campaign::RunRow run = run_row(0, point_yaml(30, ""));
  run.fault_class = "aileron-stuck+rudder-stuck";
  campaign::ResultRow a = fault_row(0, 0.5, "aileron1", 1.0);
  a.fault_class = "aileron-stuck";
  campaign::ResultRow b = fault_row(0, std::nullopt, "", std::nullopt);
  b.fault = 1;
  b.fault_class = "rudder-stuck";
  b.target = "rudder";
  db.write_run(run, {a, b}, {{0, "smac", 0, 600, 0}});
  const campaign::Report r = campaign::build_report(db);
  CHECK(r.classes ==
        std::vector<std::string>{"aileron-stuck", "aileron-stuck+rudder-stuck", "rudder-stuck"});
  CHECK(r.cell("aileron-stuck", "smac").detected == 1);
  CHECK(r.cell("rudder-stuck", "smac").faults == 1);
  CHECK(r.cell("aileron-stuck+rudder-stuck", "smac").fault_free_s == 600);
  const std::string md = campaign::report_markdown(r, false);
  const std::string rates = md.substr(0, md.find("## Delays"));
  CHECK(rates.find("aileron-stuck+rudder-stuck") == std::string::npos);       // not a fault's class
  CHECK(md.find("| aileron-stuck+rudder-stuck | 0.0") != std::string::npos);  // false alarms
}

// Issue 23: the tracking rows (an MRAC campaign's pitch tracking and its autopilot twin's),
// written, read back and judged by the tracking criteria; the diagnosers' criteria skip them.
TEST_CASE("criteria: tracking rows judged for losses, peak, settled error, the autopilot twin",
          "[campaign][criteria]") {
  TempDir dir("tracking");
  campaign::Database db((dir.path / "t.sqlite").string());
  const std::string text =
      "purpose: validation\ncriteria:\n"
      "  - {class: all, max_losses_of_control: 0, max_peak_error_rad: 0.05,\n"
      "     p50_settled_error_rad: 0.001, min_beats_autopilot_share: 1}\n"
      "  - {class: all, max_false_alarms_per_hour: 1}\n";
  db.bind_campaign({"t", "0123456789abcdef", "base.yaml", 3, 5, "c.yaml", text});
  const std::string calm = point_yaml(30, "");
  const auto row = [](int run, const std::string& c, double rms, double peak,
                      std::optional<double> settled, bool lost) {
    campaign::TrackingRow t;
    t.run = run;
    t.controller = c;
    t.from_s = 20.0;
    t.rms_rad = rms;
    t.peak_rad = peak;
    t.settled_rad = settled;
    t.lost = lost;
    if (lost) t.lost_s = 42.0;
    return t;
  };
  // Run 0: MRAC better. Run 1: MRAC worse on peak, settled 0.003. Run 2: MRAC lost control.
  db.write_run(
      run_row(0, calm), {}, {}, {},
      {row(0, "mrac", 0.001, 0.01, 0.0005, false), row(0, "autopilot", 0.002, 0.02, 0.002, false)});
  db.write_run(
      run_row(1, calm), {}, {}, {},
      {row(1, "mrac", 0.001, 0.03, 0.003, false), row(1, "autopilot", 0.002, 0.02, 0.002, false)});
  db.write_run(run_row(2, calm), {}, {}, {},
               {row(2, "mrac", 0.5, 1.5, std::nullopt, true),
                row(2, "autopilot", 0.01, 0.05, 0.004, false)});
  const std::vector<campaign::TrackingRow> back = db.tracking();
  REQUIRE(back.size() == 6);
  CHECK(back[0].controller == "autopilot");  // ordered by run, controller
  CHECK(back[1].settled_rad == Approx(0.0005));
  CHECK(back[5].lost);
  CHECK(*back[5].lost_s == 42.0);
  CHECK_FALSE(back[5].settled_rad);

  const campaign::Judgement j = campaign::judgement_of_text(text, "t");
  const campaign::Judged judged =
      campaign::judge(j, db.runs(), db.results(), db.false_alarms(), db.tracking());
  const auto verdict = [&](const std::string& who, const std::string& key) {
    for (const campaign::Verdict& v : judged.verdicts) {
      if (v.diagnoser == who && v.criterion.key == key) return v;
    }
    FAIL("no verdict " << who << " " << key);
    return campaign::Verdict{};
  };
  const campaign::Verdict losses = verdict("mrac", "max_losses_of_control");
  CHECK(*losses.figure == 1);
  CHECK_FALSE(losses.pass);
  CHECK(losses.worst_run == 2);
  CHECK(verdict("autopilot", "max_losses_of_control").pass);
  const campaign::Verdict peak = verdict("mrac", "max_peak_error_rad");
  CHECK(*peak.figure == 1.5);
  CHECK(peak.worst_run == 2);
  const campaign::Verdict settled = verdict("mrac", "p50_settled_error_rad");
  CHECK(settled.n == 2);                     // the lost run has no settled figure
  CHECK(*settled.figure == Approx(0.0005));  // nearest rank of {0.0005, 0.003}
  CHECK(settled.pass);
  const campaign::Verdict beats = verdict("mrac", "min_beats_autopilot_share");
  CHECK(*beats.figure == Approx(1.0 / 3.0));
  CHECK(beats.worst_run == 2);
  for (const campaign::Verdict& v : judged.verdicts) {
    // The twin is no candidate for the comparison, and no controller gets detection verdicts.
    CHECK_FALSE((v.diagnoser == "autopilot" && v.criterion.key == "min_beats_autopilot_share"));
    CHECK(v.criterion.key != "max_false_alarms_per_hour");
  }
  CHECK_THROWS_WITH(campaign::judgement_of_text("criteria:\n  - {p95_settled_error_s: 1}\n", "x"),
                    Catch::Contains("pNN_settled_error_rad"));
}
