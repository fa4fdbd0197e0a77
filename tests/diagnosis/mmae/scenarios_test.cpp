// SPDX-License-Identifier: MIT
// The thesis experiments (Rupp Sec. 3.5, 4.3) on the simulator: mmae-*.yaml and emmae-*.yaml
// (tests/papers/rupp/, on bases in deploy/scenarios/) run in-process through the harness,
// scored by the project's scorer. The assertions state what the measured runs show (README,
// "MMAE and EMMAE"), including the limitations.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "app/harness/harness.h"
#include "config/scenario.h"
#include "tests/support/scenario_files.h"

using namespace fdisim;

namespace {

harness::Result run(const std::string& stem, std::uint64_t seed = 1) {
  harness::Overrides o;
  o.seed = seed;
  return harness::run_scenario(testing::scenario_file(stem), o);
}

const record::FaultScore& score(const harness::Result& r) {
  REQUIRE(r.run.diagnosers.size() == 1);
  REQUIRE(r.run.diagnosers[0].scorer.scores().size() == 1);
  return r.run.diagnosers[0].scorer.scores()[0];
}

double seconds(const std::optional<std::int64_t>& ns) {
  REQUIRE(ns.has_value());
  return static_cast<double>(*ns) * 1e-9;
}

const harness::Table& diagnosis(const harness::Result& r, const std::string& name) {
  return r.signals.at("diagnosis_" + name);
}

// Share of the diagnoser's recorded steps at or after t0_s with `isolated` == target.
double share_isolated(const harness::Table& t, double t0_s, int target) {
  const std::vector<double> time = t.column("t_s");
  const std::vector<double> isolated = t.column("isolated");
  int n = 0, hit = 0;
  for (std::size_t i = 0; i < time.size(); ++i) {
    if (time[i] < t0_s) continue;
    ++n;
    if (static_cast<int>(isolated[i]) == target) ++hit;
  }
  REQUIRE(n > 0);
  return static_cast<double>(hit) / n;
}

// Share of the recorded steps in [t0_s, t1_s) with `isolated` == target.
double share_isolated_between(const harness::Table& t, double t0_s, double t1_s, int target) {
  const std::vector<double> time = t.column("t_s");
  const std::vector<double> isolated = t.column("isolated");
  int n = 0, hit = 0;
  for (std::size_t i = 0; i < time.size(); ++i) {
    if (time[i] < t0_s || time[i] >= t1_s) continue;
    ++n;
    if (static_cast<int>(isolated[i]) == target) ++hit;
  }
  REQUIRE(n > 0);
  return static_cast<double>(hit) / n;
}

// The longest stretch [s] from t0_s to the end of the run in which `target` is not isolated
// (an ambiguity phase, or a drop of the isolation).
double longest_without(const harness::Table& t, double t0_s, int target) {
  const std::vector<double> time = t.column("t_s");
  const std::vector<double> isolated = t.column("isolated");
  double longest = 0.0, since = t0_s;
  for (std::size_t i = 0; i < time.size(); ++i) {
    if (time[i] < t0_s) continue;
    if (static_cast<int>(isolated[i]) == target) {
      since = time[i];
    } else {
      longest = std::max(longest, time[i] - since);
    }
  }
  return longest;
}

// Targets of the scenarios: aileron, aileron2, rudder, rudder2, p, p2, r, r2.
constexpr int kAileron = 0, kAileron2 = 1;
constexpr double kFault_s = 4.5;

}  // namespace

// The thesis scenarios run open loop with the thesis's rate-sensor noise (Rupp Sec. 3.5). Each
// runs with the bank built from the simulator's linearisation (model: linearized, the
// `<kind>-<case>` files) and from the thesis's A.8 matrices (model: thesis,
// `<kind>-thesis-<case>`).

namespace {
// The two stems of a case, e.g. ("mmae", "aileron-hard").
std::vector<std::string> both_models(const std::string& kind, const std::string& name) {
  return {kind + "-" + name, kind + "-thesis-" + name};
}

// Mean of a column over [t0_s, t1_s).
double mean_over(const harness::Table& t, const std::string& column, double t0_s, double t1_s) {
  const std::vector<double> time = t.column("t_s");
  const std::vector<double> v = t.column(column);
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < time.size(); ++i) {
    if (time[i] < t0_s || time[i] >= t1_s) continue;
    sum += v[i];
    ++n;
  }
  REQUIRE(n > 0);
  return sum / n;
}

// Value of a column at the first recorded step at or after t_s.
double at(const harness::Table& t, const std::string& column, double t_s) {
  const std::vector<double> time = t.column("t_s");
  const std::vector<double> v = t.column(column);
  for (std::size_t i = 0; i < time.size(); ++i) {
    if (time[i] >= t_s) return v[i];
  }
  FAIL("no step at or after " << t_s);
  return 0.0;
}
}  // namespace

TEST_CASE("mmae scenario: aileron 1 hard failure, sin t (Rupp Fig. 24)", "[mmae][e2e]") {
  for (const std::string& stem : both_models("mmae", "aileron-hard")) {
    for (std::uint64_t seed : {1, 2}) {
      const harness::Result r = run(stem, seed);
      const record::FaultScore& s = score(r);
      INFO(stem << " seed " << seed << ": detection " << seconds(s.detection_delay_ns)
                << " s, first isolated as " << s.isolated_as);
      CHECK(seconds(s.detection_delay_ns) < 0.3);
      CHECK(s.isolated_as == "aileron");  // right on the first isolation
      CHECK(seconds(s.isolation_delay_ns) < 0.5);
      CHECK(r.run.diagnosers[0].scorer.false_alarm_times_ns().empty());
      CHECK(share_isolated(diagnosis(r, "mmae"), 5.0, kAileron) > 0.95);
    }
  }
}

TEST_CASE("mmae scenario: aileron 1 hard failure, sin 0.5t: detected, ambiguous (Rupp Fig. 22)",
          "[mmae][e2e]") {
  for (const std::string& stem : both_models("mmae", "aileron-hard-slow")) {
    INFO(stem);
    const harness::Result r = run(stem);
    const record::FaultScore& s = score(r);
    CHECK(seconds(s.detection_delay_ns) < 0.3);
    CHECK(r.run.diagnosers[0].scorer.false_alarm_times_ns().empty());
    // The slow input leaves the two ailerons hard to tell apart: the bank wanders (Fig. 22).
    CHECK(share_isolated(diagnosis(r, "mmae"), 5.0, kAileron) < 0.8);
  }
}

namespace {
// A roll-rate sensor failure, isolated as p within max_s and no false alarm, with both models.
void check_rollrate_isolated(const std::string& kind, const std::string& name, double max_s) {
  for (const std::string& stem : both_models(kind, name)) {
    INFO(stem);
    const harness::Result r = run(stem);
    const record::FaultScore& s = score(r);
    CHECK(s.isolated_as == "p");
    CHECK(seconds(s.isolation_delay_ns) < max_s);
    CHECK(r.run.diagnosers[0].scorer.false_alarm_times_ns().empty());
  }
}
}  // namespace

TEST_CASE("mmae scenario: roll-rate sensor 1 hard failure (Rupp Fig. 26)", "[mmae][e2e]") {
  check_rollrate_isolated("mmae", "rollrate-hard", 0.3);
}

TEST_CASE("mmae scenario: lock-in-place of aileron 2 is not isolated (Rupp Fig. 28)",
          "[mmae][e2e]") {
  for (const std::string& stem : both_models("mmae", "aileron2-lock")) {
    INFO(stem);
    const harness::Result r = run(stem);
    const record::FaultScore& s = score(r);
    // The limitation the thesis shows: hard-failure hypotheses cannot explain a locked surface;
    // the bank wanders between the other hypotheses.
    CHECK(s.isolated_as != "aileron2");
    CHECK(share_isolated(diagnosis(r, "mmae"), 5.0, kAileron2) < 0.5);
  }
}

namespace {
// The goal of issue 7 on a lock-in-place run: isolated within 2 s, no ambiguity phase (nor
// later drop) longer than 1 s, and the stuck position estimated to within max_mean_error_rad
// on average and 2 deg at worst once isolated; with `max_share_beyond_2deg` > 0, the estimate
// may leave the 2 deg band for that share of the steps (the jump rule's false triggers widen
// the estimate for a few steps).
void check_lock_goal(const harness::Result& r, double max_mean_error_rad,
                     double max_share_beyond_2deg = 0.0) {
  const record::FaultScore& s = score(r);
  const harness::Table& d = diagnosis(r, "emmae");
  const double detected_s = kFault_s + seconds(s.detection_delay_ns);
  INFO("detection " << seconds(s.detection_delay_ns) << " s, isolation "
                    << seconds(s.isolation_delay_ns) << " s");
  CHECK(s.isolated_as == "aileron2");
  CHECK(seconds(s.isolation_delay_ns) < 2.0);
  CHECK(longest_without(d, detected_s, kAileron2) < 1.0);
  CHECK(r.run.diagnosers[0].scorer.false_alarm_times_ns().empty());
  // The estimated stuck position against the surface's position, from 1.5 s after the fault.
  const std::vector<double> t = d.column("t_s");
  const std::vector<double> estimate = d.column("param_aileron2");
  const double truth_rad = r.signals.at("surface_deflections").column("aileron2_rad").back();
  constexpr double k2Deg_rad = 0.0349;
  double worst = 0.0, sum = 0.0;
  int n = 0, beyond = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < kFault_s + 1.5) continue;
    const double error = std::abs(estimate[i] - truth_rad);
    worst = std::max(worst, error);
    sum += error;
    if (error > k2Deg_rad) ++beyond;
    ++n;
  }
  REQUIRE(n > 0);
  INFO("stuck at " << truth_rad << " rad, estimate error mean " << sum / n << " worst " << worst
                   << ", beyond 2 deg " << beyond << " of " << n << " steps");
  CHECK(sum / n < max_mean_error_rad);
  if (max_share_beyond_2deg > 0.0) {
    CHECK(static_cast<double>(beyond) / n < max_share_beyond_2deg);
  } else {
    CHECK(worst < k2Deg_rad);
  }
}
}  // namespace

TEST_CASE("emmae scenario: lock-in-place of aileron 2 within the goal (Rupp Fig. 34)",
          "[emmae][e2e]") {
  for (const std::string& stem : both_models("emmae", "aileron2-lock")) {
    for (std::uint64_t seed : {1, 2, 3}) {
      INFO(stem << " seed " << seed);
      check_lock_goal(run(stem, seed), 0.0087);  // 0.5 deg
    }
  }
}

TEST_CASE("emmae scenario: lock-in-place of aileron 2 with the autopilot on", "[emmae][e2e]") {
  for (std::uint64_t seed : {1, 2}) {
    INFO("seed " << seed);
    check_lock_goal(run("emmae-aileron2-lock-autopilot", seed), 0.0175);  // 1 deg
  }
}

TEST_CASE("emmae scenario: roll-rate sensor emitting 0.5 + 0.5 sin 2t (Rupp Fig. 40)",
          "[emmae][e2e]") {
  check_rollrate_isolated("emmae", "rollrate-signal", 0.2);
}

// The jump (Fig. 36) and why aileron 2 takes over only after about 3 s (docs/schemes/emmae.md,
// "Clones: the jump and the square wave"): the clones' B columns are parallel (aileron 2 = 0.6 x
// aileron 1), so "aileron 1 stuck with a moving parameter theta1 = 0.4 a1 + 0.6 a2" explains the
// data as well as "aileron 2 stuck"; only the pseudo-noise prior separates them.
TEST_CASE("emmae scenario: jump of aileron 2 (Rupp Fig. 36), and why it is slow", "[emmae][e2e]") {
  for (const std::string& stem : both_models("emmae", "aileron2-jump")) {
    INFO(stem);
    const harness::Result r = run(stem);
    const record::FaultScore& s = score(r);
    const harness::Table& d = diagnosis(r, "emmae");
    CHECK(seconds(s.detection_delay_ns) < 0.2);
    // As in Fig. 36 the jump is first taken for aileron 1 (which explains it with a smaller
    // parameter step, its efficiency being higher), which holds aileron 2 at the floor...
    CHECK(s.isolated_as == "aileron");
    CHECK(at(d, "p_aileron2", kFault_s + 0.5) < 0.002);
    // ...while aileron 1's EKF follows the parameter that mimics the fault, and its residuals
    // are almost those of aileron 2's: the evidence for aileron 2 accrues slowly.
    const std::vector<double> t = d.column("t_s");
    const std::vector<double> theta1 = d.column("param_aileron");
    const harness::Table& surfaces = r.signals.at("surface_deflections");
    const std::vector<double> ts = surfaces.column("t_s");
    const std::vector<double> a1 = surfaces.column("aileron_rad");
    const std::vector<double> a2 = surfaces.column("aileron2_rad");
    double sum = 0.0;
    int n = 0;
    for (std::size_t i = 0, j = 0; i < t.size(); ++i) {
      if (t[i] < kFault_s + 1.0 || t[i] >= kFault_s + 3.5) continue;
      while (j + 1 < ts.size() && ts[j] < t[i]) ++j;
      sum += std::abs(theta1[i] - (0.4 * a1[j] + 0.6 * a2[j]));
      ++n;
    }
    REQUIRE(n > 0);
    INFO("aileron 1's parameter against the mimicking one: mean error " << sum / n << " rad");
    CHECK(sum / n < 0.02);  // the parameter itself swings by +-0.1 rad
    const double nis_nf = mean_over(d, "nis_no_failure", kFault_s + 1.0, kFault_s + 3.5);
    const double nis_a1 = mean_over(d, "nis_aileron", kFault_s + 1.0, kFault_s + 3.5);
    const double nis_a2 = mean_over(d, "nis_aileron2", kFault_s + 1.0, kFault_s + 3.5);
    INFO("mean NIS: no failure " << nis_nf << ", aileron " << nis_a1 << ", aileron2 " << nis_a2);
    CHECK(nis_a1 > nis_a2);
    CHECK(nis_a1 - nis_a2 < 0.05 * (nis_nf - nis_a2));
    // Aileron 2 holds over the last 2 s.
    CHECK(share_isolated(d, 8.0, kAileron2) > 0.95);
  }
}

// NOT MET (hence [!shouldfail]): Fig. 38 isolates the square wave about 4.5 s after the
// failure; here, with the thesis's set-up, aileron 2 is never isolated with the 4 s period (see
// the two tests below). The jump rule on the thesis's set-up does not make this hold either
// (README: its R_r = 1 leaves the NIS test blind); the matched banks with the rule resolve every
// edge within 1 s ("emmae adaptive: the square wave"), but hold aileron 2 only 64-97 % of each
// half period, so this 90 % criterion is not met there either.
TEST_CASE("emmae scenario: square-wave failure of aileron 2 isolated (Rupp Fig. 38)",
          "[emmae][e2e][!shouldfail]") {
  for (const std::string& stem : both_models("emmae", "aileron2-square")) {
    INFO(stem);
    const harness::Result r = run(stem);
    CHECK(seconds(score(r).detection_delay_ns) < 0.2);
    CHECK(share_isolated(diagnosis(r, "emmae"), 11.0, kAileron2) > 0.9);
  }
}

// Why: every edge of the wave is a jump, taken for aileron 1 at once (as in the jump test), and
// aileron 2's probability does not reach the declaration threshold in the 2 s to the next edge.
TEST_CASE("emmae scenario: square wave, every edge is taken for aileron 1", "[emmae][e2e]") {
  for (const std::string& stem : both_models("emmae", "aileron2-square")) {
    const harness::Result r = run(stem);
    const harness::Table& d = diagnosis(r, "emmae");
    const std::vector<double> t = d.column("t_s");
    const std::vector<double> isolated = d.column("isolated");
    const std::vector<double> p2 = d.column("p_aileron2");
    for (double edge_s : {5.0, 7.0, 9.0}) {
      INFO(stem << ", edge at " << edge_s << " s");
      bool aileron1_soon = false;
      double p2_max = 0.0;
      for (std::size_t i = 0; i < t.size(); ++i) {
        if (t[i] < edge_s || t[i] >= edge_s + 2.0) continue;
        if (t[i] < edge_s + 0.2 && static_cast<int>(isolated[i]) == kAileron) aileron1_soon = true;
        p2_max = std::max(p2_max, p2[i]);
      }
      CHECK(aileron1_soon);
      CHECK(p2_max < 0.8);
    }
  }
}

// The same wave with a 12 s period (edges 6 s apart): aileron 2 takes over after each edge and
// holds to the next one.
TEST_CASE("emmae scenario: square wave with 6 s between edges is isolated", "[emmae][e2e]") {
  const harness::Result r = run("emmae-thesis-aileron2-square-long");
  const harness::Table& d = diagnosis(r, "emmae");
  CHECK(r.run.diagnosers[0].scorer.false_alarm_times_ns().empty());
  CHECK(at(d, "isolated", 5.15) == kAileron);  // the edge, taken for aileron 1
  CHECK(share_isolated_between(d, 8.5, 11.0, kAileron2) > 0.95);
  CHECK(share_isolated_between(d, 14.5, 17.0, kAileron2) > 0.95);
}

// The banks matched to the plant (actuator_lag, rr_from_sensors; not the thesis's set-up): the
// evidence between the clones accrues faster, no false alarm.
TEST_CASE("emmae matched: lock-in-place of aileron 2 within the goal", "[emmae][e2e]") {
  for (std::uint64_t seed : {1, 2, 3}) {
    INFO("seed " << seed);
    check_lock_goal(run("emmae-thesis-matched-aileron2-lock", seed), 0.0087);
  }
}

TEST_CASE("emmae matched: the jump is isolated as aileron 2 within the thesis's 2 s",
          "[emmae][e2e]") {
  for (std::uint64_t seed : {1, 2, 3}) {
    INFO("seed " << seed);
    const harness::Result r = run("emmae-thesis-matched-aileron2-jump", seed);
    const record::FaultScore& s = score(r);
    const harness::Table& d = diagnosis(r, "emmae");
    CHECK(r.run.diagnosers[0].scorer.false_alarm_times_ns().empty());
    CHECK(s.isolated_as == "aileron");  // still first taken for aileron 1
    const std::vector<double> t = d.column("t_s");
    const std::vector<double> isolated = d.column("isolated");
    double first_s = -1.0;
    for (std::size_t i = 0; i < t.size() && first_s < 0.0; ++i) {
      if (static_cast<int>(isolated[i]) == kAileron2) first_s = t[i];
    }
    INFO("aileron 2 isolated at " << first_s << " s");
    CHECK(first_s > kFault_s);
    CHECK(first_s < kFault_s + 2.0);
    // Later drops are short (the plant's noise), not a return to aileron 1.
    CHECK(longest_without(d, first_s, kAileron2) < 0.5);
    CHECK(share_isolated(d, first_s, kAileron) == 0.0);
  }
}

TEST_CASE("emmae matched: the square wave, isolated after the first edge, lost at the next",
          "[emmae][e2e]") {
  const harness::Result r = run("emmae-thesis-matched-aileron2-square");
  const harness::Table& d = diagnosis(r, "emmae");
  CHECK(r.run.diagnosers[0].scorer.false_alarm_times_ns().empty());
  CHECK(share_isolated_between(d, 5.0, 7.0, kAileron2) > 0.1);  // within the first half period
  CHECK(share_isolated(d, 7.0, kAileron2) < 0.5);               // every edge: aileron 1 again
}

// The matched banks with the jump rule (emmae-thesis-matched-adaptive-*, ours): a small base
// Q_p and, per failure EKF, Q_p raised for one step when its NIS window passes the chi-square
// bound. The goal of issue 7 (isolated within 2 s, no ambiguity phase longer than 1 s) holds for
// the lock, the jump and every edge of the square wave (README "MMAE and EMMAE", "The jump
// rule": seeds 1-10 measured, 1-5 asserted here).
namespace {
// The first time [s] `target` is isolated at or after t0_s, -1 if never.
double first_isolated(const harness::Table& t, double t0_s, int target) {
  const std::vector<double> time = t.column("t_s");
  const std::vector<double> isolated = t.column("isolated");
  for (std::size_t i = 0; i < time.size(); ++i) {
    if (time[i] >= t0_s && static_cast<int>(isolated[i]) == target) return time[i];
  }
  return -1.0;
}
}  // namespace

TEST_CASE("emmae adaptive: lock-in-place of aileron 2 within the goal", "[emmae][e2e]") {
  for (std::uint64_t seed : {1, 2, 3}) {
    INFO("seed " << seed);
    // Measured (seeds 1-10): mean error 0.0016-0.0045 rad; a false trigger of the jump rule
    // takes the estimate out of the 2 deg band for 5-35 ms, 0-1.4 % of the steps.
    check_lock_goal(run("emmae-thesis-matched-adaptive-aileron2-lock", seed), 0.0087, 0.05);
  }
}

TEST_CASE("emmae adaptive: the jump is isolated within 1 s, no ambiguity phase over 1 s",
          "[emmae][e2e]") {
  for (std::uint64_t seed : {1, 2, 3, 4, 5}) {
    INFO("seed " << seed);
    const harness::Result r = run("emmae-thesis-matched-adaptive-aileron2-jump", seed);
    const record::FaultScore& s = score(r);
    const harness::Table& d = diagnosis(r, "emmae");
    CHECK(r.run.diagnosers[0].scorer.false_alarm_times_ns().empty());
    CHECK(seconds(s.detection_delay_ns) < 0.2);
    const double first_s = first_isolated(d, kFault_s, kAileron2);
    INFO("aileron 2 isolated at " << first_s << " s");
    CHECK(first_s > kFault_s);
    CHECK(first_s < kFault_s + 1.0);  // measured 0.07-0.65 s after the jump
    CHECK(longest_without(d, kFault_s + seconds(s.detection_delay_ns), kAileron2) < 1.0);
    CHECK(share_isolated(d, 6.5, kAileron2) > 0.9);
  }
}

TEST_CASE("emmae adaptive: the square wave, every edge resolved within 1 s", "[emmae][e2e]") {
  constexpr double kStart_s = 5.0, kHalfPeriod_s = 2.0;
  for (std::uint64_t seed : {1, 2, 3, 4, 5}) {
    INFO("seed " << seed);
    const harness::Result r = run("emmae-thesis-matched-adaptive-aileron2-square", seed);
    const harness::Table& d = diagnosis(r, "emmae");
    CHECK(r.run.diagnosers[0].scorer.false_alarm_times_ns().empty());
    const double first_s = first_isolated(d, kStart_s, kAileron2);
    CHECK(first_s > kStart_s);
    CHECK(first_s < kStart_s + 0.5);  // measured 0.065-0.115 s
    // Each edge is a new jump: a short ambiguity (other hypotheses absorb it first), then
    // aileron 2 again, well before the next edge (measured: longest 0.42-0.72 s, seeds 1-10).
    CHECK(longest_without(d, first_s, kAileron2) < 1.0);
    for (double edge_s = kStart_s + kHalfPeriod_s; edge_s < 15.0; edge_s += kHalfPeriod_s) {
      INFO("edge at " << edge_s << " s");
      CHECK(share_isolated_between(d, edge_s, edge_s + kHalfPeriod_s, kAileron2) > 0.5);
    }
  }
}

// The same square wave with Q_p from the rule of the scenario file (0.03 instead of 0.0005).
TEST_CASE("emmae scenario: square-wave failure with Q_p from the change rule", "[emmae][e2e]") {
  for (std::uint64_t seed : {1, 2}) {
    INFO("seed " << seed);
    const harness::Result r = run("emmae-aileron2-square-qp", seed);
    const record::FaultScore& s = score(r);
    CHECK(seconds(s.detection_delay_ns) < 0.2);
    CHECK(r.run.diagnosers[0].scorer.false_alarm_times_ns().empty());
    const harness::Table& d = diagnosis(r, "emmae");
    // aileron 2 isolated within 2 s of the failure (5 s), and for most of the rest of the run;
    // each edge of the square wave is briefly taken for aileron 1 again.
    const std::vector<double> t = d.column("t_s");
    const std::vector<double> isolated = d.column("isolated");
    double first_s = -1.0;
    for (std::size_t i = 0; i < t.size() && first_s < 0.0; ++i) {
      if (static_cast<int>(isolated[i]) == kAileron2) first_s = t[i];
    }
    CHECK(first_s > 5.0);
    CHECK(first_s < 7.0);
    CHECK(share_isolated(d, 7.0, kAileron2) > 0.6);
  }
}

TEST_CASE("scenario test_inputs: read, resolved only when given", "[mmae]") {
  const config::Scenario s = config::load_scenario(testing::scenario_file("emmae-aileron2-lock"));
  REQUIRE(s.test_inputs.size() == 3);
  CHECK(s.test_inputs[1].surface == "aileron2");
  CHECK(s.test_inputs[1].surface_index == 3);  // aileron, elevator, rudder, aileron2, rudder2
  CHECK(s.test_inputs[2].amplitude_rad == Approx(-15.0 * M_PI / 180.0));
  CHECK(config::test_input_rad(s.test_inputs[0], 500'000'000) ==
        Approx(s.test_inputs[0].amplitude_rad * std::sin(0.5)));
  const std::string text = config::to_yaml(s);
  CHECK(text.find("test_inputs") != std::string::npos);
  const config::Scenario plain =
      config::load_scenario(testing::scenario_file("rupp-mmae-redundant"));
  CHECK(plain.test_inputs.empty());
  CHECK(config::to_yaml(plain).find("test_inputs") == std::string::npos);
}
