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

SCENARIO("smac-fdi-paper: the five stuck surfaces of Sec. 4", "[e2e]") {
  static const harness::Result r = run("smac-fdi-paper");  // once, not once per THEN
  const record::FdiScorer& s = testing::scorer_of(r);
  REQUIRE(s.scores().size() == 5);
  CHECK(r.summary_json.find("\"smac\"") != std::string::npos);
  THEN("there is no false alarm") { CHECK(s.false_alarm_times_ns().empty()); }
  THEN("every fault's removal is seen within 2 s") {
    for (std::size_t i = 0; i < 5; ++i) {
      INFO(s.faults()[i].target);
      CHECK(seconds(s.scores()[i].removal_delay_ns) < 2.0);
    }
  }
  THEN("every fault is isolated as its own surface") {
    for (std::size_t i = 0; i < 5; ++i) {
      INFO(s.faults()[i].target);
      CHECK(s.scores()[i].isolated_as == s.faults()[i].target);
    }
  }
  THEN("the aileron and elevator faults are detected within 1 s") {
    for (std::size_t i : {0u, 1u, 3u, 4u}) {
      INFO(s.faults()[i].target);
      CHECK(seconds(s.scores()[i].detection_delay_ns) < 1.0);
    }
  }
  THEN("the aileron and elevator faults are isolated within 4 s") {
    for (std::size_t i : {0u, 1u, 3u, 4u}) {
      INFO(s.faults()[i].target);
      CHECK(seconds(s.scores()[i].isolation_delay_ns) < 4.0);
    }
  }
  THEN("the -1 deg rudder fault is found within 10 s (paper 1 s / 4 s: not met)") {
    // Measured 4.06 s detection, 4.98 s isolation (seeds 1-5: 3.3-4.5 s / 4.2-5.4 s): its
    // residual is about 0.008 rad/s per degree of command/position gap (README, SMAC-FDI).
    CHECK(seconds(s.scores()[2].isolation_delay_ns) < 10.0);
  }
}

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

SCENARIO("smac-fdi-paper-yaw: the stiffer yaw loop finds the rudder within about 1 s", "[e2e]") {
  // The test bed's yaw option (a_y sideslip term, yaw damper x2; rudder health test re-tuned):
  // seed 1 rudder 0.82 s / 1.74 s; seeds 1-10 detection 0.78-1.08 s, isolation 1.70-2.06 s,
  // no false alarm, none misisolated; elevator2 at seed 3 6.06 s (README, SMAC-FDI, "The yaw
  // loop"). Against smac-fdi-paper's 4.06 s / 4.98 s at seed 1.
  static const harness::Result r = run("smac-fdi-paper-yaw");  // once, not once per THEN
  const record::FdiScorer& s = testing::scorer_of(r);
  REQUIRE(s.scores().size() == 5);
  THEN("there is no false alarm") { CHECK(s.false_alarm_times_ns().empty()); }
  THEN("every fault is isolated as its own surface, its removal seen within 2 s") {
    check_isolated_right_and_removed(s);
  }
  THEN("the rudder is detected within 1.5 s and isolated within 4 s") {
    CHECK(seconds(s.scores()[2].detection_delay_ns) < 1.5);
    CHECK(seconds(s.scores()[2].isolation_delay_ns) < 4.0);
  }
  THEN("the aileron and elevator faults keep within 1 s and 4 s") { check_paper_delays(s, {0, 1, 3, 4}); }
}

SCENARIO("smac-fdi-paper-yaw-stiff: the rudder excited at 2 Hz, detected within 1 s", "[e2e]") {
  // The stiffest yaw loop of the trade-off (a_y term 0.03 at 0.05 s, yaw damper x5) with the
  // rudder's health test at 2 Hz, f_i3 0.1 Hz, 3 s (the others at the paper's 1 Hz): seed 1
  // rudder 0.50 s / 2.76 s; seeds 1-10 detection 0.50-0.78 s, isolation 2.76-3.18 s, no false
  // alarm, none misisolated (README, SMAC-FDI, "The yaw loop").
  static const harness::Result r = run("smac-fdi-paper-yaw-stiff");
  const record::FdiScorer& s = testing::scorer_of(r);
  REQUIRE(s.scores().size() == 5);
  THEN("there is no false alarm") { CHECK(s.false_alarm_times_ns().empty()); }
  THEN("every fault is isolated as its own surface, its removal seen within 2 s") {
    check_isolated_right_and_removed(s);
  }
  THEN("every fault, the rudder too, is detected within 1 s and isolated within 4 s") {
    check_paper_delays(s, {0, 1, 2, 3, 4});
  }
}

SCENARIO("smac-fdi-fault-free-turbulence: 600 s of turbulence, no alarm", "[e2e]") {
  // Three diagnosers side by side: the adaptive threshold (Remark 1), the normalised
  // detector, and the normalised detector with the lock-in health evaluation (which excites
  // at 6 deg / 2.5 Hz once it searches); with the fixed threshold there are 28-39 false alarms
  // (README, SMAC-FDI). Seeds 1-10: none for any of the three.
  const harness::Result r = run("smac-fdi-fault-free-turbulence");
  CHECK(testing::scorer_of(r, "smac").false_alarm_times_ns().empty());
  CHECK(testing::scorer_of(r, "smac_norm").false_alarm_times_ns().empty());
  CHECK(testing::scorer_of(r, "smac_lockin").false_alarm_times_ns().empty());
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

SCENARIO("smac-fdi-wind-lockin: no false alarm, no misisolation, four of five found (seed 1)",
         "[e2e]") {
  // The lock-in health evaluation (README, SMAC-FDI). Seed 1: aileron1 3.74 s, aileron2
  // 17.14 s, elevator1 3.92 s, elevator2 9.36 s; the rudder is not detected (the normalised
  // detector's limit). Seeds 1-10: 42 of the 43 detected faults isolated right, none wrong,
  // no false alarm (with release_fraction 0.8; without it the alarm chattered at its threshold
  // after the rudder fault at seeds 6 and 8).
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
  THEN("the aileron and elevator faults are isolated right within 20 s") {
    for (std::size_t i : {0u, 1u, 3u, 4u}) {
      INFO(s.faults()[i].target);
      CHECK(s.scores()[i].isolated_as == s.faults()[i].target);
      CHECK(seconds(s.scores()[i].isolation_delay_ns) < 20.0);
    }
  }
}
