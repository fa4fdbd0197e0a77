// SPDX-License-Identifier: MIT
// The offline SFDI experiments (closed loop, no middleware; see sfdi_harness.h): Table 4, the
// air-data faults, an 1800 s fault-free flight and the KF/KFI comparison of Fig. 6. Weights
// are tuned here by the same code as sfdi_tune (fault-free runs, seeds other than the test's).

#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "sfdi_harness.h"

using namespace fdisim;
using namespace fdisim::sfdi_test;

namespace {

constexpr std::uint64_t kFaultSeed = 7;

RunSetup tuned_setup() {
  RunSetup s = default_setup();
  RunSetup t = s;
  t.duration_s = 1800.0;
  s.observer.weights = tune(t, {1000, 1001}, kTuningMargin);
  return s;
}

// Known gaps (see docs/schemes/sfdi-observer.md, Not met): detected, but first charging the
// integrator of a coupled channel, so isolated wrongly.
bool known_gap(const SensorFault& f) {
  return f.name == "r-step" || f.name == "r-drift" || f.name == "V-step";
}

void check_fault(RunSetup s, const SensorFault& f, bool check_paper_delay) {
  s.fault = f;
  s.duration_s = f.start_s + 40.0;
  s.seed = kFaultSeed;
  const RunResult r = run(s);
  INFO("fault " << f.name << ": detected " << r.detected << " at " << r.detection_time_s
                << " s, isolated " << r.isolated);
  REQUIRE(r.detected);
  CHECK_FALSE(r.false_alarm);
  CHECK(r.isolated == f.channel);
  const double paper = paper_delay_s(f.name);
  if (check_paper_delay && !std::isnan(paper)) {
    INFO("delay " << detection_delay_ns(s, r) * 1e-9 << " s, Table 4 " << paper << " s");
    CHECK(detection_delay_ns(s, r) <= std::llround(paper * 1e9));
  }
}

}  // namespace

TEST_CASE(
    "SFDI detects and isolates the Table 4 faults on p, q and the accelerometers "
    "within the paper's delays, and the alpha and beta bias steps",
    "[sfdi][e2e]") {
  const RunSetup s = tuned_setup();
  for (const SensorFault& f : table4_faults(60.0)) {
    if (!known_gap(f)) check_fault(s, f, true);
  }
}

// The known gaps: a fault on r is detected within about 3 s but isolated as beta (a yaw-rate
// bias looks much like a turn to an observer without attitude outputs), a 10 m/s airspeed
// bias as alpha. Marked shouldfail: it reports as soon as one of them is fixed.
TEST_CASE("SFDI isolates the faults on r (Table 4) and V", "[sfdi][e2e][!shouldfail]") {
  const RunSetup s = tuned_setup();
  for (const SensorFault& f : table4_faults(60.0)) {
    if (known_gap(f)) check_fault(s, f, true);
  }
}

TEST_CASE("SFDI raises no false alarm in 1800 s of fault-free turbulent flight", "[sfdi][e2e]") {
  RunSetup s = tuned_setup();
  s.duration_s = 1800.0;
  s.seed = 42;  // not a tuning seed
  const RunResult r = run(s);
  INFO("false alarm at " << r.detection_time_s << " s on channel " << r.isolated);
  CHECK_FALSE(r.detected);
  CHECK(r.observer_steps == 18000);
}

// With the default (small) process noise neither observer spreads a gyro bias much into its
// states, so the comparison is made, as in Sec. 4.1, with one gain design for both: here
// with ten times the default process noise, where the KF's state estimate follows the fault.
TEST_CASE("KFI couples a p fault less into the other residuals than KF (Fig. 6)", "[sfdi][e2e]") {
  RunSetup s = default_setup();
  s.observer.gain = diagnosis::sfdi::default_gain_design(0.1);
  s.observer.gain.process_std *= 10.0;
  s.observer.variant = diagnosis::sfdi::ObserverVariant::kf;
  const CouplingResult kf = coupling(s);
  s.observer.variant = diagnosis::sfdi::ObserverVariant::kfi;
  const CouplingResult kfi = coupling(s);
  INFO("coupling KF " << kf.coupling << ", KFI " << kfi.coupling);
  CHECK(kfi.coupling < kf.coupling);        // measured 0.041 against 0.072
  CHECK(kfi.z[3] > 0.5 * 5.0 * kDegToRad);  // KFI's p residual carries most of the 5 deg/s
}
