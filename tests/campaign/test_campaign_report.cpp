// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <string>

#include "app/campaign/campaign_db.h"
#include "app/campaign/campaign_report.h"
#include "tests/support/temp_dir.h"

using namespace fdisim;
using fdisim::testing::TempDir;

namespace {

campaign::ResultRow result(int run, const std::string& diagnoser, const std::string& target,
                           bool can_isolate, std::optional<double> detection,
                           const std::string& isolated_as, std::optional<double> isolation) {
  campaign::ResultRow r;
  r.run = run;
  r.diagnoser = diagnoser;
  r.kind = diagnoser + "_kind";
  r.fault_class = target == "p" ? "gyro" : "surface";
  r.fault_kind = target == "p" ? "bias" : "stuck";
  r.target = target;
  r.magnitude = 1.0;
  r.start_s = 10.0;
  r.can_isolate = can_isolate;
  r.detected = detection.has_value();
  r.detection_delay_s = detection;
  r.alarm_at_start = detection && *detection == 0.0;
  r.isolated_as = isolated_as;
  r.isolation_delay_s = isolation;
  r.isolation_correct = isolated_as == target;
  // As the scorer would have it with the right target held from its first isolation to the
  // fault's 30 s end, and nothing right otherwise.
  if (r.isolation_correct) r.correct_isolation_delay_s = isolation;
  r.correct_isolation_share = r.isolation_correct ? (30.0 - 10.0 - *isolation) / 30.0 : 0.0;
  if (detection || isolation) {
    const double first_alarm = std::min(detection.value_or(99.0), isolation.value_or(99.0));
    r.longest_ambiguity_s =
        r.isolation_correct ? *isolation - first_alarm : 30.0 - 10.0 - first_alarm;
  }
  return r;
}

campaign::RunRow run_row(int index, const std::string& fault_class,
                         const std::string& status = "ok") {
  return {index,
          static_cast<std::uint64_t>(100 + index),
          fault_class,
          status,
          status == "ok" ? "" : "boom",
          0.5,
          "name: x\n",
          status == "ok" ? "00000000000000aa" : ""};
}

}  // namespace

TEST_CASE("campaign report: quantiles are nearest-rank", "[campaign]") {
  const std::vector<double> v{1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  CHECK(*campaign::quantile(v, 0.5) == 5);
  CHECK(*campaign::quantile(v, 0.95) == 10);
  CHECK(*campaign::quantile(v, 0.0) == 1);
  CHECK_FALSE(campaign::quantile({}, 0.5));
}

TEST_CASE("campaign report: rates, delays, n/a and false alarms of a tiny database", "[campaign]") {
  TempDir dir("campaign-report");
  campaign::Database db((dir.path / "db.sqlite").string());
  db.bind_campaign({"tiny", "0123456789abcdef", "base.yaml", 5, 1});
  // surface class: A detects 2 of 2 (1 s, 3 s) and isolates 1 correctly; B (sensors only)
  // detects 1.
  db.write_run(run_row(0, "surface"),
               {result(0, "A", "rudder", true, 1.0, "rudder", 2.0),
                result(0, "B", "rudder", false, 0.0, "p", 0.6)},
               {{0, "A", 0, 10.0}, {0, "B", 1, 10.0}});
  db.write_run(run_row(1, "surface"),
               {result(1, "A", "rudder", true, 3.0, "aileron", 4.0),
                result(1, "B", "rudder", false, std::nullopt, "", std::nullopt)},
               {{1, "A", 0, 10.0}, {1, "B", 0, 10.0}});
  // gyro class: A cannot isolate p; B isolates it.
  db.write_run(run_row(2, "gyro"),
               {result(2, "A", "p", false, std::nullopt, "", std::nullopt),
                result(2, "B", "p", true, 0.25, "p", 0.25)},
               {{2, "A", 0, 10.0}, {2, "B", 0, 10.0}});
  // fault-free: 36 s, A raises 1 false alarm.
  db.write_run(run_row(3, "fault-free"), {}, {{3, "A", 1, 36.0, 18.0}, {3, "B", 0, 36.0, 0.0}});
  db.write_run(run_row(4, "gyro", "failed"), {}, {});
  db.write_run(run_row(5, "fault-free"), {}, {},
               {{"A", "A_kind", 3000, 10}, {"B", "B_kind", 500, 10}});
  db.write_run(run_row(6, "fault-free"), {}, {}, {{"A", "A_kind", 1000, 10}});

  const campaign::Report r = campaign::build_report(db);
  CHECK(r.runs == 7);
  CHECK(r.failed == 1);
  REQUIRE(r.diagnosers == std::vector<std::string>{"A", "B"});
  REQUIRE(r.classes == std::vector<std::string>{"fault-free", "gyro", "surface"});
  const campaign::Cell& a_surface = r.cell("surface", "A");
  CHECK(a_surface.faults == 2);
  CHECK(a_surface.detected == 2);
  CHECK(a_surface.isolable == 2);
  CHECK(a_surface.isolated_correctly == 1);
  CHECK(a_surface.detection_delays_s == std::vector<double>{1.0, 3.0});
  CHECK(r.cell("gyro", "A").isolable == 0);
  CHECK(r.cell("fault-free", "A").false_alarms == 1);
  CHECK(r.cell("fault-free", "A").fault_free_s == 36.0);

  const std::string md = campaign::write_report(r, (dir.path / "out").string(), false);
  CHECK(std::filesystem::exists(dir.path / "out" / "report.md"));
  // Detection: A 100% (2/2) on the surface class, B 50% (1/2), already in alarm at the start.
  CHECK(md.find("| surface | 100% (2/2) | 50% (1/2), 1 at start |") != std::string::npos);
  // Isolation: B cannot isolate the rudder (n/a, not 0), A cannot isolate p.
  CHECK(md.find("| surface | 50% (1/2) | n/a |") != std::string::npos);
  CHECK(md.find("| gyro | n/a | 100% (1/1) |") != std::string::npos);
  // Delays median / p95 / max.
  CHECK(md.find("| surface | A | 2 | 1.00 / 3.00 / 3.00 | 2.00 / 2.00 / 2.00 |") !=
        std::string::npos);
  // Ambiguity over the faults with an alarm: A on the surface class 1 s (isolated right at 2 s
  // after an alarm at 1 s) and 17 s (wrong: from 3 s to the end); shares 18/30 and 0: 30%.
  CHECK(a_surface.ambiguities_s == std::vector<double>{1.0, 17.0});
  CHECK(md.find("| surface | A | 2 | 1.00 / 17.00 / 17.00 | 30% |") != std::string::npos);
  CHECK(md.find("| gyro | B | 1 | 0.00 / 0.00 / 0.00 | 66% |") != std::string::npos);  // 19.75 / 30
  CHECK(md.find("| surface | B |") == md.rfind("| surface | B |"));  // B not in the ambiguity table
  // False alarms: A 1 in 36 s fault-free + 0 in 30 s of the others = 1 per 66 s = 54.5 per hour.
  // A was in alarm 18 s of those 66 s (27%), 50% of the fault-free run.
  CHECK(md.find("| fault-free | 100.0 (1 in 0.01 h; 50% in alarm) |") != std::string::npos);
  CHECK(md.find("| **all** | 54.5 (1 in 0.02 h; 27% in alarm) |") != std::string::npos);
  // Cost: A (3000 + 1000) / 20 = 200 ns per step.
  CHECK(md.find("| A | A_kind | 20 | 200 |") != std::string::npos);
  CHECK(md.find("| 4 | boom |") != std::string::npos);
}

TEST_CASE("campaign report: draws the figures with gnuplot", "[campaign]") {
  TempDir dir("campaign-report");
  campaign::Database db((dir.path / "db.sqlite").string());
  db.bind_campaign({"tiny", "0123456789abcdef", "base.yaml", 1, 1});
  db.write_run(run_row(0, "surface"), {result(0, "A", "rudder", true, 1.0, "rudder", 2.0)},
               {{0, "A", 0, 10.0}});
  campaign::write_report(campaign::build_report(db), (dir.path / "out").string(), true);
  for (const char* png : {"detection.png", "isolation.png", "delays.png"}) {
    CHECK(std::filesystem::file_size(dir.path / "out" / png) > 1000);
  }
}

TEST_CASE("campaign database: a results table without the ambiguity columns is refused",
          "[campaign]") {
  TempDir dir("campaign-old-db");
  const std::string path = (dir.path / "old.sqlite").string();
  {
    campaign::Database db(path);
    db.exec("DROP TABLE results");
    db.exec(
        "CREATE TABLE results (run INTEGER, fault INTEGER, diagnoser TEXT, removal_delay_s REAL)");
  }
  CHECK_THROWS_WITH(campaign::Database(path), Catch::Contains("written by an older fdisim") &&
                                                  Catch::Contains("correct_isolation_delay_s"));
}
