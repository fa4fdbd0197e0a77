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
  for (std::int64_t t = static_cast<std::int64_t>(t0 * 10); t < static_cast<std::int64_t>(t1 * 10); ++t) {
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
  feed(s, 2, 2.3, true, -1);   // false alarm at 2 s
  feed(s, 2.3, 10, false, -1);
  feed(s, 10, 21, true, 0);    // the fault
  feed(s, 21, 30, false, -1);  // cleared 1 s after its end
  feed(s, 30, 30.1, false, 0); // an isolation out of the blue: false alarm at 30 s
  feed(s, 30.1, 40, false, -1);
  REQUIRE(s.false_alarm_times_ns().size() == 2);
  CHECK(s.false_alarm_times_ns()[0] == 2 * kS);
  CHECK(s.false_alarm_times_ns()[1] == 30 * kS);
  CHECK(*s.scores()[0].removal_delay_ns == kS);
}

SCENARIO("a missed fault and a misisolation are reported as such") {
  FdiScorer s({{0, "elevator1", "stuck", 10 * kS, 20 * kS}, {1, "elevator2", "stuck", 30 * kS, kNever}},
              {"elevator1", "elevator2"});
  feed(s, 0, 30, false, -1);   // the first fault is never seen
  feed(s, 30, 31, true, -1);
  feed(s, 31, 50, true, 0);    // the second is isolated as elevator1
  CHECK_FALSE(s.scores()[0].detection_delay_ns);
  CHECK_FALSE(s.scores()[0].removal_delay_ns);
  CHECK(*s.scores()[1].detection_delay_ns == 0);
  CHECK(s.scores()[1].isolated_as == "elevator1");
  CHECK_FALSE(s.scores()[1].removal_delay_ns);  // it never ends
  CHECK(s.false_alarm_times_ns().empty());
}

SCENARIO("a detection still raised when the next fault begins counts for it at once") {
  FdiScorer s({{0, "a", "stuck", 10 * kS, 20 * kS}, {1, "b", "stuck", 25 * kS, 30 * kS}}, {"a", "b"});
  feed(s, 0, 10, false, -1);
  feed(s, 10, 40, true, -1);  // never cleared
  CHECK(*s.scores()[0].detection_delay_ns == 0);
  CHECK_FALSE(s.scores()[0].removal_delay_ns);
  CHECK(*s.scores()[1].detection_delay_ns == 0);
  CHECK(s.false_alarm_times_ns().empty());
}
