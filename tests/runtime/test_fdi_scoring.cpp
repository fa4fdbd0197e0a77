// SPDX-License-Identifier: MIT
// The scoring definitions of the run summary (components/record/fdi_scoring.h) on hand-made
// verdict sequences.
#include <catch2/catch.hpp>

#include <limits>

#include "components/record/fdi_scoring.h"

using fdisim::record::FdiScorer;
using fdisim::record::ScoredFault;

namespace {
constexpr std::int64_t kS = 1'000'000'000;
constexpr std::int64_t kNever = std::numeric_limits<std::int64_t>::max();

// Feeds a 10 Hz diagnoser from t0 to t1 (exclusive) with constant verdicts.
void feed(FdiScorer& s, double t0, double t1, bool detected, int isolated) {
  for (std::int64_t t = static_cast<std::int64_t>(t0 * 10); t < static_cast<std::int64_t>(t1 * 10);
       ++t) {
    s.add(t * kS / 10, detected, isolated);
  }
}
}  // namespace

SCENARIO("a fault detected, isolated and cleared is scored with its three delays") {
  FdiScorer s({{0, "aileron1", "stuck", 10 * kS, 40 * kS}}, {"aileron1", "aileron2"});
  feed(s, 0, 10.5, false, -1);
  feed(s, 10.5, 13.2, true, -1);
  feed(s, 13.2, 41.3, true, 0);
  feed(s, 41.3, 60, false, -1);
  const auto& score = s.scores().at(0);
  CHECK(*score.detection_delay_ns == kS / 2);
  CHECK(*score.isolation_delay_ns == 32 * kS / 10);
  CHECK(score.isolated_as == "aileron1");
  CHECK(*score.removal_delay_ns == 13 * kS / 10);
  CHECK(s.false_alarm_times_ns().empty());
}

SCENARIO("alarms with no fault active are false alarms, the tail of a fault is not") {
  FdiScorer s({{0, "rudder", "stuck", 10 * kS, 20 * kS}}, {"rudder"});
  feed(s, 0, 2, false, -1);
  feed(s, 2, 2.3, true, -1);  // false alarm at 2 s
  feed(s, 2.3, 10, false, -1);
  feed(s, 10, 21, true, 0);     // the fault
  feed(s, 21, 30, false, -1);   // cleared 1 s after its end
  feed(s, 30, 30.1, false, 0);  // an isolation out of the blue: false alarm at 30 s
  feed(s, 30.1, 40, false, -1);
  REQUIRE(s.false_alarm_times_ns().size() == 2);
  CHECK(s.false_alarm_times_ns()[0] == 2 * kS);
  CHECK(s.false_alarm_times_ns()[1] == 30 * kS);
  CHECK(*s.scores()[0].removal_delay_ns == kS);
}

SCENARIO("a missed fault and a misisolation are reported as such") {
  FdiScorer s(
      {{0, "elevator1", "stuck", 10 * kS, 20 * kS}, {1, "elevator2", "stuck", 30 * kS, kNever}},
      {"elevator1", "elevator2"});
  feed(s, 0, 30, false, -1);  // the first fault is never seen
  feed(s, 30, 31, true, -1);
  feed(s, 31, 50, true, 0);  // the second is isolated as elevator1
  CHECK_FALSE(s.scores()[0].detection_delay_ns);
  CHECK_FALSE(s.scores()[0].removal_delay_ns);
  CHECK(*s.scores()[1].detection_delay_ns == 0);
  CHECK(s.scores()[1].isolated_as == "elevator1");
  CHECK_FALSE(s.scores()[1].removal_delay_ns);  // it never ends
  CHECK(s.false_alarm_times_ns().empty());
}

SCENARIO("a detection still raised when the next fault begins counts for it at once") {
  FdiScorer s({{0, "a", "stuck", 10 * kS, 20 * kS}, {1, "b", "stuck", 25 * kS, 30 * kS}},
              {"a", "b"});
  feed(s, 0, 10, false, -1);
  feed(s, 10, 40, true, -1);  // never cleared
  CHECK(*s.scores()[0].detection_delay_ns == 0);
  CHECK_FALSE(s.scores()[0].removal_delay_ns);
  CHECK(*s.scores()[1].detection_delay_ns == 0);
  CHECK(s.false_alarm_times_ns().empty());
}

SCENARIO("the ambiguity of a fault is its longest stretch without its own target isolated") {
  // aileron2 fails at 10 s: aileron1 is isolated first (wrong), then nothing, then aileron2 with
  // a short drop, as EMMAE does on the clone ailerons.
  FdiScorer s({{0, "aileron2", "stuck", 10 * kS, 20 * kS}}, {"aileron1", "aileron2"});
  feed(s, 0, 10.3, false, -1);
  feed(s, 10.3, 10.5, true, -1);  // first alarm at 10.3 s: the stretch starts here
  feed(s, 10.5, 12.0, true, 0);   // wrong target
  feed(s, 12.0, 12.4, true, -1);  // nothing
  feed(s, 12.4, 15.0, true, 1);   // right
  feed(s, 15.0, 15.2, true, -1);  // a 0.2 s drop
  feed(s, 15.2, 25.0, true, 1);   // right to the end, then held past the fault's end
  const auto& score = s.scores().at(0);
  CHECK(score.isolated_as == "aileron1");
  CHECK(*score.isolation_delay_ns == 5 * kS / 10);
  CHECK(*score.correct_isolation_delay_ns == 24 * kS / 10);
  CHECK(score.longest_ambiguity_ns == 21 * kS / 10);  // 10.3 .. 12.4 s
  // 100 active steps (10 s at 10 Hz), of which 26 + 48 isolate aileron2.
  CHECK(score.active_steps == 100);
  CHECK(score.correct_isolation_share() == Approx(0.74));
}

SCENARIO("a fault never isolated right is ambiguous from its first alarm to its end") {
  FdiScorer s({{0, "rudder", "stuck", 10 * kS, 20 * kS}}, {"rudder", "aileron1"});
  feed(s, 0, 14, false, -1);
  feed(s, 14, 30, true, 1);
  const auto& score = s.scores().at(0);
  CHECK_FALSE(score.correct_isolation_delay_ns);
  CHECK(score.correct_isolation_share() == 0.0);
  CHECK(score.longest_ambiguity_ns == 6 * kS);
}

SCENARIO("a fault isolated right at once has no ambiguity, and an absence ends a stretch") {
  FdiScorer s({{0, "p", "bias", 10 * kS, 30 * kS}}, {"p"});
  feed(s, 0, 10, false, -1);
  feed(s, 10, 13, true, 0);
  CHECK(s.scores()[0].longest_ambiguity_ns == 0);
  feed(s, 13, 14, true, -1);  // 1 s without the target
  s.rejoin();                 // absent 14..20 s: not scored
  feed(s, 20, 20.5, true, -1);
  feed(s, 20.5, 30, true, 0);
  CHECK(s.scores()[0].longest_ambiguity_ns == kS);
}
