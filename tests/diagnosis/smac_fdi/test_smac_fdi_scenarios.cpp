// SPDX-License-Identifier: MIT
// The smac-fdi-* scenarios through the harness, scored by the project's scorer (the run
// summary's diagnosis.smac section). The paper (Sec. 4) reports detection within 1 s,
// isolation within about 4 s, removal within 2 s and no false alarm. What this project's
// loop meets is asserted; what it does not is bounded by what was measured and said so
// (README, section SMAC-FDI).
#include <catch2/catch.hpp>

#include <initializer_list>

#include "smac_scenario_run.h"

using namespace fdisim;

namespace {

double seconds(const std::optional<std::int64_t>& ns) {
  REQUIRE(ns.has_value());
  return static_cast<double>(*ns) * 1e-9;
}

harness::Result run(const std::string& stem) {
  harness::Overrides o;
  o.record = false;
  harness::Result r = harness::run_scenario(testing::smac_scenario_path(stem), o);
  testing::print_scores(stem, testing::scorer_of(r));
  return r;
}

}  // namespace

namespace {
// Sec. 4's verdicts: every fault isolated as its own surface, its removal seen within 2 s.
void check_isolated_right_and_removed(const record::FdiScorer& s) {
  for (std::size_t i = 0; i < s.faults().size(); ++i) {
    INFO(s.faults()[i].target);
    CHECK(s.scores()[i].isolated_as == s.faults()[i].target);
    CHECK(seconds(s.scores()[i].removal_delay_ns) < 2.0);
  }
}

// Sec. 4's delays for the listed faults: detection within 1 s, isolation within about 4 s.
void check_paper_delays(const record::FdiScorer& s, std::initializer_list<std::size_t> faults) {
  for (std::size_t i : faults) {
    INFO(s.faults()[i].target);
    CHECK(seconds(s.scores()[i].detection_delay_ns) < 1.0);
    CHECK(seconds(s.scores()[i].isolation_delay_ns) < 4.0);
  }
}
}  // namespace

SCENARIO("smac-fdi-paper: the five stuck surfaces of Sec. 4, within the paper's figures", "[e2e]") {
  // The test bed's stiff yaw loop, the rudder's health test at 2 Hz with the coherent AHE
  // detector (README, SMAC-FDI). Seed 1: rudder 0.50 s / 2.22 s. Seeds 1-50 (250 faults):
  // detection <= 0.88 s, isolation <= 3.46 s (one elevator1 at 4.72 s, seed 28), removal
  // <= 1.94 s (one rudder at 2.08 s, seed 43), no false alarm, none misisolated.
  static const harness::Result r = run("smac-fdi-paper");  // once, not once per THEN
  const record::FdiScorer& s = testing::scorer_of(r);
  REQUIRE(s.scores().size() == 5);
  CHECK(r.summary_json.find("\"smac\"") != std::string::npos);
  THEN("there is no false alarm") { CHECK(s.false_alarm_times_ns().empty()); }
  THEN("every fault is isolated as its own surface, its removal seen within 2 s") {
    check_isolated_right_and_removed(s);
  }
  THEN("every fault, the rudder too, is detected within 1 s and isolated within 4 s") {
    check_paper_delays(s, {0, 1, 2, 3, 4});
  }
}

SCENARIO("smac-fdi-paper-default-loop: the rudder is slow with the default autopilot", "[e2e]") {
  // Measured 4.06 s detection, 4.98 s isolation at seed 1 (seeds 1-10: 3.30-5.88 s /
  // 4.22-6.80 s): its residual is about 0.008 rad/s per degree of command/position gap, and
  // this loop opens the gap slowly (README, SMAC-FDI, "Why the rudder is slow").
  static const harness::Result r = run("smac-fdi-paper-default-loop");
  const record::FdiScorer& s = testing::scorer_of(r);
  REQUIRE(s.scores().size() == 5);
  THEN("there is no false alarm") { CHECK(s.false_alarm_times_ns().empty()); }
  THEN("every fault is isolated as its own surface, its removal seen within 2 s") {
    check_isolated_right_and_removed(s);
  }
  THEN("the aileron and elevator faults keep within 1 s and 4 s") {
    check_paper_delays(s, {0, 1, 3, 4});
  }
  THEN("the -1 deg rudder fault is found within 10 s (paper 1 s / 4 s: not met)") {
    CHECK(seconds(s.scores()[2].detection_delay_ns) > 1.0);  // what the stiff loop changes
    CHECK(seconds(s.scores()[2].isolation_delay_ns) < 10.0);
  }
}

SCENARIO("smac-fdi-fault-free-turbulence: 600 s of turbulence, no alarm", "[e2e]") {
  // Two detectors side by side: the adaptive threshold (Remark 1) and the normalised one; with
  // the fixed threshold there are 28-39 false alarms (README, SMAC-FDI). Seeds 1-10: none.
  const harness::Result r = run("smac-fdi-fault-free-turbulence");
  CHECK(testing::scorer_of(r, "smac").false_alarm_times_ns().empty());
  CHECK(testing::scorer_of(r, "smac_norm").false_alarm_times_ns().empty());
}

SCENARIO("smac-fdi-fault-free-turbulence-lockin: the lock-in diagnoser, active, no alarm",
         "[e2e]") {
  // smac-fdi-wind-lockin's diagnoser, exciting at 6 deg / 2.5 Hz when it searches. Seeds 1-10
  // and 21-30: none; seeds 11-20: one (seed 17 at 246.88 s, the detector; README, SMAC-FDI).
  const harness::Result r = run("smac-fdi-fault-free-turbulence-lockin");
  CHECK(testing::scorer_of(r).false_alarm_times_ns().empty());
}

SCENARIO("smac-fdi-wind-adaptive: no false alarm, no misisolation (seed 1)", "[e2e]") {
  // What holds at the scenario's seed: at seed 1 it detects none of the five faults; the
  // other seeds and seed 4's misisolation are in the README.
  const harness::Result r = run("smac-fdi-wind-adaptive");
  const record::FdiScorer& s = testing::scorer_of(r);
  CHECK(s.false_alarm_times_ns().empty());
  for (std::size_t i = 0; i < s.scores().size(); ++i) {
    INFO(s.faults()[i].target);
    if (!s.scores()[i].isolated_as.empty())
      CHECK(s.scores()[i].isolated_as == s.faults()[i].target);
  }
}

SCENARIO("smac-fdi-wind-normalized: no false alarm, the first elevator found (seed 1)", "[e2e]") {
  // Seed 1: aileron1 detected (0.82 s) but not isolated, aileron2 and elevator2 misisolated
  // as their partner, the rudder missed (README, SMAC-FDI: not met).
  const harness::Result r = run("smac-fdi-wind-normalized");
  const record::FdiScorer& s = testing::scorer_of(r);
  CHECK(s.false_alarm_times_ns().empty());
  CHECK(seconds(s.scores()[3].detection_delay_ns) < 2.0);
  CHECK(s.scores()[3].isolated_as == "elevator1");
  CHECK(seconds(s.scores()[3].isolation_delay_ns) < 4.0);
}

SCENARIO("smac-fdi-wind-lockin: no false alarm, no misisolation, all five found (seed 1)",
         "[e2e]") {
  // The lock-in health evaluation (README, SMAC-FDI) with phase 7's detector (the spread a
  // plain average only over the arming time, learned at 0.001 Hz; no air-data prefilter).
  // Seed 1: aileron1 3.28 s, aileron2 19.72 s, rudder 11.80 s, elevator1 4.60 s, elevator2
  // 9.30 s (phase 5: the rudder not detected). Seeds 1-10: 49 detected, 47 isolated right,
  // none wrong, no false alarm; held-out seeds 11-20: 49 right, none wrong, 2 false alarms
  // (docs/notes/smac-fdi-history.md, phase 7: seed 15's a late lock-in verdict, seed 17's the
  // detector; Phase 8: no option tried removes them without losing right isolations);
  // held-out seeds 21-30 (phase 8, run once): 49 right, none wrong, no false alarm.
  static const harness::Result r = run("smac-fdi-wind-lockin");  // once, not once per THEN
  const record::FdiScorer& s = testing::scorer_of(r);
  REQUIRE(s.scores().size() == 5);
  THEN("there is no false alarm") { CHECK(s.false_alarm_times_ns().empty()); }
  THEN("no fault is isolated as another surface") {
    for (std::size_t i = 0; i < 5; ++i) {
      INFO(s.faults()[i].target);
      if (!s.scores()[i].isolated_as.empty()) {
        CHECK(s.scores()[i].isolated_as == s.faults()[i].target);
      }
    }
  }
  THEN("every fault is isolated right within 20 s") {
    for (std::size_t i : {0u, 1u, 2u, 3u, 4u}) {
      INFO(s.faults()[i].target);
      CHECK(s.scores()[i].isolated_as == s.faults()[i].target);
      CHECK(seconds(s.scores()[i].isolation_delay_ns) < 20.0);
    }
  }
}
