// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <atomic>
#include <map>
#include <stdexcept>
#include <string>

#include "app/campaign/campaign_db.h"
#include "app/campaign/campaign_draw.h"
#include "app/campaign/campaign_runner.h"
#include "app/run/simulation.h"
#include "config/diagnoser_kinds.h"
#include "runtime/run_fingerprint.h"
#include "tests/campaign/campaign_fixture.h"

using namespace fdisim;
using fdisim::testing::TempDir;

namespace {

// Everything of a database that must be reproducible (no wall times, no step costs).
std::string content(const campaign::Database& db) {
  std::string text;
  for (const campaign::RunRow& r : db.runs()) {
    text += std::to_string(r.index) + " " + std::to_string(r.seed) + " " + r.fault_class + " " +
            r.status + " " + r.error + " " + r.fingerprint + " " +
            std::to_string(r.scenario_yaml.size()) + "\n";
  }
  for (const campaign::ResultRow& r : db.results()) {
    text += std::to_string(r.run) + " " + r.diagnoser + " " + r.target + " " +
            std::to_string(r.detected) + " " +
            (r.detection_delay_s ? std::to_string(*r.detection_delay_s) : "-") + " " +
            r.isolated_as + " " + (r.removal_delay_s ? std::to_string(*r.removal_delay_s) : "-") +
            "\n";
  }
  for (const campaign::FalseAlarmRow& f : db.false_alarms()) {
    text += std::to_string(f.run) + " " + f.diagnoser + " " + std::to_string(f.count) + " " +
            std::to_string(f.fault_free_s) + " " + std::to_string(f.alarm_s) + "\n";
  }
  return text;
}

// A scheme that throws in its first step when the scenario's seed is odd (and detects nothing
// otherwise): a run that fails inside run_in_process.
class Throwing final : public diagnosis::Diagnoser {
 public:
  explicit Throwing(bool fail) : fail_(fail) {}
  const std::vector<std::string>& target_names() const override { return targets_; }
  const std::vector<std::string>& signal_names() const override { return targets_; }
  void step(const diagnosis::Observation&, diagnosis::Verdict&) override {
    if (fail_) throw std::runtime_error("campaign test: this scheme fails on odd seeds");
  }

 private:
  bool fail_;
  std::vector<std::string> targets_;
};

void register_throwing_kind() {
  if (config::find_diagnoser_kind("campaign_test_throws")) return;
  config::DiagnoserKind k;
  k.kind = "campaign_test_throws";
  k.description = "test only";
  k.make = [](config::MapReader& params,
              const config::DiagnoserContext& c) -> std::unique_ptr<diagnosis::Diagnoser> {
    params.finish();
    if (!c.trim) return nullptr;
    return std::make_unique<Throwing>(c.scenario.seed % 2 == 1);
  };
  config::register_diagnoser_kind(std::move(k));
}

}  // namespace

TEST_CASE("campaign runner: results do not depend on jobs or order", "[campaign]") {
  TempDir dir("campaign");
  const campaign::Campaign c = campaign::load_campaign(testing::write_tiny_campaign(dir, 6));
  campaign::Database one((dir.path / "one.sqlite").string());
  campaign::Database three((dir.path / "three.sqlite").string());
  campaign::RunnerOptions o;
  o.jobs = 1;
  const campaign::RunnerSummary s1 = campaign::run_campaign(c, one, o);
  o.jobs = 3;
  const campaign::RunnerSummary s3 = campaign::run_campaign(c, three, o);
  CHECK(s1.ran == 6);
  CHECK(s3.ran == 6);
  CHECK(s1.failed == 0);
  CHECK(content(one) == content(three));
  CHECK(one.results().size() > 0);
}

TEST_CASE("campaign runner: a run that throws is recorded and the others go on", "[campaign]") {
  register_throwing_kind();
  TempDir dir("campaign");
  const std::string path =
      testing::write_tiny_campaign(dir, 6, "  - {name: bad, kind: campaign_test_throws}\n");
  const campaign::Campaign c = campaign::load_campaign(path);
  campaign::Database db((dir.path / "db.sqlite").string());
  campaign::RunnerOptions o;
  o.jobs = 2;
  const campaign::RunnerSummary s = campaign::run_campaign(c, db, o);
  CHECK(s.ran == 6);
  int failed = 0;
  int ok = 0;
  for (const campaign::RunRow& r : db.runs()) {
    if (r.seed % 2 == 1) {
      ++failed;
      CHECK(r.status == "failed");
      CHECK(r.error.find("fails on odd seeds") != std::string::npos);
      CHECK(r.fingerprint.empty());
      CHECK_FALSE(r.scenario_yaml.empty());
    } else {
      ++ok;
      CHECK(r.status == "ok");
    }
  }
  CHECK(s.failed == failed);
  CHECK(failed > 0);
  CHECK(ok > 0);
}

TEST_CASE("campaign runner: an interrupted campaign resumes to the same database", "[campaign]") {
  TempDir dir("campaign");
  const campaign::Campaign c = campaign::load_campaign(testing::write_tiny_campaign(dir, 5));
  campaign::Database whole((dir.path / "whole.sqlite").string());
  campaign::RunnerOptions o;
  o.jobs = 1;
  campaign::run_campaign(c, whole, o);

  campaign::Database part((dir.path / "part.sqlite").string());
  std::atomic<bool> stop{false};
  o.stop = &stop;
  o.progress = [&](int done, int) {
    if (done >= 2) stop = true;
  };
  const campaign::RunnerSummary first = campaign::run_campaign(c, part, o);
  CHECK(first.interrupted);
  CHECK(first.ran == 2);
  CHECK(part.recorded_runs().size() == 2);
  stop = false;
  o.progress = nullptr;
  const campaign::RunnerSummary second = campaign::run_campaign(c, part, o);
  CHECK(second.skipped == 2);
  CHECK(second.ran == 3);
  CHECK_FALSE(second.interrupted);
  CHECK(content(part) == content(whole));
}

TEST_CASE("campaign database: content of a run and its replay", "[campaign]") {
  TempDir dir("campaign");
  const campaign::Campaign c = campaign::load_campaign(testing::write_tiny_campaign(dir, 12));
  campaign::Database db((dir.path / "db.sqlite").string());
  campaign::run_campaign(c, db, campaign::RunnerOptions{});
  REQUIRE(db.campaign());
  CHECK(db.campaign()->file_hash == c.file_hash);
  CHECK(db.campaign()->runs == 12);

  // Another campaign file may not write into this database.
  campaign::Campaign other = c;
  other.file_hash = "0000000000000000";
  CHECK_THROWS_AS(campaign::run_campaign(other, db, campaign::RunnerOptions{}), campaign::DbError);

  const std::vector<campaign::RunRow> runs = db.runs();
  REQUIRE(runs.size() == 12);
  std::map<int, std::string> class_of;
  for (const campaign::RunRow& r : runs) class_of[r.index] = r.fault_class;
  int sensor_rows = 0;
  for (const campaign::ResultRow& r : db.results()) {
    CHECK(r.diagnoser == "smac");
    CHECK(r.kind == "smac_fdi");
    CHECK(r.fault_class == class_of[r.run]);
    CHECK(r.fault_class != "fault-free");
    // SMAC-FDI isolates surfaces only.
    CHECK(r.can_isolate == (r.fault_class == "aileron-stuck"));
    if (r.fault_class == "gyro-bias") {
      ++sensor_rows;
      CHECK(r.fault_kind == "bias");
      CHECK(r.end_s);
      CHECK(r.magnitude >= 5.0);
      CHECK(r.magnitude <= 10.0);
    }
    CHECK(r.detected == r.detection_delay_s.has_value());
    CHECK(r.alarm_at_start == (r.detected && *r.detection_delay_s < 0.02));
    CHECK(r.isolation_correct == (!r.isolated_as.empty() && r.isolated_as == r.target));
  }
  (void)sensor_rows;
  const std::vector<campaign::FalseAlarmRow> alarms = db.false_alarms();
  CHECK(alarms.size() == 12);
  for (const campaign::FalseAlarmRow& f : alarms) {
    CHECK(f.fault_free_s >= 0.0);
    // 201 SMAC-FDI steps of 20 ms when the whole run is fault-free.
    CHECK(f.fault_free_s <= 4.02 + 1e-9);
    CHECK(f.alarm_s <= f.fault_free_s);
    if (class_of[f.run] == "fault-free") CHECK(f.fault_free_s == Approx(4.02));
  }
  const std::vector<campaign::StepCostRow> costs = db.step_costs();
  REQUIRE(costs.size() == 1);
  CHECK(costs[0].steps == 12 * (4 * 50 + 1));
  CHECK(costs[0].total_ns > 0);

  // Each stored scenario replays (as `fdisim run` would) to the stored fingerprint.
  for (const campaign::RunRow& r : {runs[0], runs[5]}) {
    const config::Scenario s = config::load_scenario_text(r.scenario_yaml, c.base.source_path);
    CHECK(runtime::to_hex(run_in_process(s, RunOptions{}).fingerprint) == r.fingerprint);
  }
}

// Issue 23: an MRAC campaign with autopilot_twin writes each run's pitch tracking for the MRAC
// and for the run flown again with the plain autopilot; the run's fingerprint is the MRAC's.
TEST_CASE("runner: an MRAC campaign records the tracking of the MRAC and its autopilot twin",
          "[campaign][runner]") {
  TempDir dir("mrac-campaign");
  const std::string path =
      dir.write("campaign.yaml",
                std::string("name: mrac-tiny\nbase: ") + FDISIM_SOURCE_DIR +
                    "/deploy/scenarios/mrac-hold.yaml\nruns: 2\nseed: 3\nautopilot_twin: true\n"
                    "dispersions:\n  duration_s: 12\n  faults:\n"
                    "    - {class: stuck, targets: [elevator, elevator2, elevator3], kind: stuck,"
                    " magnitude: [2, 3], random_sign: true, start_s: [2, 4]}\n");
  const campaign::Campaign c = campaign::load_campaign(path);
  CHECK(c.autopilot_twin);
  campaign::Database db((dir.path / "m.sqlite").string());
  const campaign::RunnerSummary s = campaign::run_campaign(c, db, {});
  CHECK(s.ran == 2);
  CHECK(s.failed == 0);
  const std::vector<campaign::TrackingRow> rows = db.tracking();
  REQUIRE(rows.size() == 4);
  for (const campaign::TrackingRow& r : rows) {
    CHECK(r.peak_rad > 0.0);
    CHECK(r.settled_rad);
    CHECK(r.from_s >= 2.0);
  }
  CHECK(rows[0].controller == "autopilot");
  CHECK(rows[1].controller == "mrac");
  CHECK(rows[0].rms_rad != rows[1].rms_rad);  // two different flights
  // The run's fingerprint is the MRAC run's (replayable with fdisim run).
  const campaign::DrawnRun drawn = campaign::draw_run(c, 0);
  CHECK(db.runs()[0].fingerprint ==
        runtime::to_hex(run_in_process(drawn.scenario, {}).fingerprint));
  // A base without components.mrac has nothing to compare.
  const std::string bad = dir.write(
      "bad.yaml",
      std::string("name: bad\nbase: ") + FDISIM_SOURCE_DIR +
          "/deploy/scenarios/straight-and-level.yaml\nruns: 1\nseed: 3\n"
          "autopilot_twin: true\ndispersions:\n  faults:\n    - {class: none, kind: none}\n");
  CHECK_THROWS_WITH(campaign::load_campaign(bad), Catch::Contains("no components.mrac"));
}
