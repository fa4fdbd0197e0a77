// SPDX-License-Identifier: MIT
// The SFDI observer in the simulator (kind `sfdi`), through the project's harness and scorer:
// the twelve Table 4 faults, the air-data bias steps, the 1800 s fault-free flight and the
// KF/KFI coupling of Fig. 6. Scenarios: tests/papers/sfdi-observer/sfdi-*.yaml,
// deploy/scenarios/sfdi-fault-free.yaml.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "app/harness/harness.h"
#include "tests/support/scenario_files.h"

using namespace fdisim;

namespace {

std::string scenario(const std::string& name) { return testing::scenario_file(name); }

const record::FdiScorer& sfdi_scorer(const harness::Result& r) {
  REQUIRE(r.run.diagnosers.size() == 1);
  REQUIRE(r.run.diagnosers[0].kind == "sfdi");
  return r.run.diagnosers[0].scorer;
}

// Runs a one-fault scenario without CSVs; checks detection, isolation to the faulty channel,
// no false alarm and, when paper_delay_s > 0, detection delay <= the paper's (Table 4).
void check_fault(const std::string& name, const std::string& channel, double paper_delay_s) {
  harness::Overrides o;
  o.record = false;
  const harness::Result r = harness::run_scenario(scenario(name), o);
  const record::FdiScorer& s = sfdi_scorer(r);
  REQUIRE(s.scores().size() == 1);
  const record::FaultScore& f = s.scores()[0];
  const double detect_s = f.detection_delay_ns ? *f.detection_delay_ns * 1e-9 : -1.0;
  INFO(name << ": detection delay " << detect_s << " s (Table 4: " << paper_delay_s
            << " s), isolated as '" << f.isolated_as << "', false alarms "
            << s.false_alarm_times_ns().size());
  std::cout << "sfdi " << name << ": detection " << detect_s << " s, isolated as '" << f.isolated_as
            << "' (Table 4 " << paper_delay_s << " s)\n";
  REQUIRE(f.detection_delay_ns.has_value());
  CHECK(s.false_alarm_times_ns().empty());
  CHECK(f.isolated_as == channel);
  if (paper_delay_s > 0.0) CHECK(detect_s <= paper_delay_s);
}

}  // namespace

// SFDI Table 4: channel, fault, the paper's detection delay on flight data [s]. With the gain
// designed for the turbulence and roll/pitch/heading aiding (README "SFDI observer") every
// row is detected and isolated within the paper's delay at the scenarios' seed.
TEST_CASE("sfdi table4 p step 5 deg/s", "[sfdi][e2e]") {
  check_fault("sfdi-table4-p-step", "p", 4.5);
}
TEST_CASE("sfdi table4 p drift 5 deg/s^2", "[sfdi][e2e]") {
  check_fault("sfdi-table4-p-drift", "p", 2.8);
}
TEST_CASE("sfdi table4 q step 5 deg/s", "[sfdi][e2e]") {
  check_fault("sfdi-table4-q-step", "q", 1.1);
}
TEST_CASE("sfdi table4 q drift 5 deg/s^2", "[sfdi][e2e]") {
  check_fault("sfdi-table4-q-drift", "q", 2.9);
}
TEST_CASE("sfdi table4 r step 5 deg/s", "[sfdi][e2e]") {
  check_fault("sfdi-table4-r-step", "r", 1.3);
}
TEST_CASE("sfdi table4 r drift 5 deg/s^2", "[sfdi][e2e]") {
  check_fault("sfdi-table4-r-drift", "r", 1.7);
}
TEST_CASE("sfdi table4 ax step 5 m/s^2", "[sfdi][e2e]") {
  check_fault("sfdi-table4-ax-step", "ax", 6.5);
}
TEST_CASE("sfdi table4 ax drift 2 m/s^3", "[sfdi][e2e]") {
  check_fault("sfdi-table4-ax-drift", "ax", 6.2);
}
TEST_CASE("sfdi table4 ay step 5 m/s^2", "[sfdi][e2e]") {
  check_fault("sfdi-table4-ay-step", "ay", 6.5);
}
TEST_CASE("sfdi table4 ay drift 2 m/s^3", "[sfdi][e2e]") {
  check_fault("sfdi-table4-ay-drift", "ay", 6.1);
}
TEST_CASE("sfdi table4 az step 5 m/s^2", "[sfdi][e2e]") {
  check_fault("sfdi-table4-az-step", "az", 3.6);
}
TEST_CASE("sfdi table4 az drift 2 m/s^3", "[sfdi][e2e]") {
  check_fault("sfdi-table4-az-drift", "az", 4.5);
}

// Air-data bias steps: detected and isolated (no Table 4 delay). The beta step is isolated as
// ay at seeds 8 and 9 (README "SFDI observer"); the test runs the scenarios' seed 7.
TEST_CASE("sfdi airdata airspeed step 10 m/s", "[sfdi][e2e]") {
  check_fault("sfdi-airdata-airspeed-step", "airspeed", 0.0);
}
TEST_CASE("sfdi airdata alpha step 3 deg", "[sfdi][e2e]") {
  check_fault("sfdi-airdata-alpha-step", "alpha", 0.0);
}
TEST_CASE("sfdi airdata beta step 3 deg", "[sfdi][e2e]") {
  check_fault("sfdi-airdata-beta-step", "beta", 0.0);
}

// Zero false alarms alone would pass trivially once the observer has diverged (it holds its
// state and says nothing), so the observer must also still be valid at the end.
TEST_CASE("sfdi fault-free 1800 s in turbulence: no false alarm, observer valid throughout",
          "[sfdi][e2e]") {
  const harness::Result r = harness::run_scenario(scenario("sfdi-fault-free"));
  REQUIRE(r.scenario.duration_ns >= 1800'000'000'000LL);
  const record::FdiScorer& s = sfdi_scorer(r);
  const std::vector<double> diverged = r.signals.at("diagnosis_sfdi").column("diverged");
  INFO("false alarms: " << s.false_alarm_times_ns().size()
                        << ", diverged at the end: " << diverged.back());
  CHECK(s.false_alarm_times_ns().empty());
  CHECK(diverged.back() == 0.0);
}

namespace {

// rms over [t0, t1) of the change a fault makes to residual.<ch> (fault run minus the same
// seed's run with the fault moved past the window).
double rms_change(const harness::Table& with, const harness::Table& without, const std::string& ch,
                  double t0_s, double t1_s) {
  const std::vector<double> t = with.column("t_s");
  const std::vector<double> a = with.column("residual." + ch);
  const std::vector<double> b = without.column("residual." + ch);
  REQUIRE(a.size() == b.size());
  double sum = 0.0;
  int n = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (t[k] < t0_s || t[k] >= t1_s) continue;
    sum += (a[k] - b[k]) * (a[k] - b[k]);
    ++n;
  }
  REQUIRE(n > 0);
  return std::sqrt(sum / n);
}

// Coupling of a p fault into the other gyro residuals (SFDI Fig. 6): the larger rms change
// of the q or r residual over the rms change of the p residual, 10 s to 20 s.
double fig6_coupling(const std::string& name) {
  const harness::Result with = harness::run_scenario(scenario(name));
  harness::Overrides late;
  late.faults.push_back({0, 29.9, std::nullopt});
  const harness::Result without = harness::run_scenario(scenario(name), late);
  const harness::Table& a = with.signals.at("diagnosis_sfdi");
  const harness::Table& b = without.signals.at("diagnosis_sfdi");
  const double p = rms_change(a, b, "p", 10.0, 20.0);
  const double q = rms_change(a, b, "q", 10.0, 20.0);
  const double r = rms_change(a, b, "r", 10.0, 20.0);
  std::cout << "sfdi " << name << ": rms change of residual p " << p << ", q " << q << ", r " << r
            << " rad/s; coupling " << std::max(q, r) / p << "\n";
  return std::max(q, r) / p;
}

}  // namespace

TEST_CASE("sfdi Fig. 6: the KFI couples a p fault less into q and r than the KF", "[sfdi][e2e]") {
  const double kf = fig6_coupling("sfdi-fig6-kf");
  const double kfi = fig6_coupling("sfdi-fig6-kfi");
  INFO("coupling KF " << kf << ", KFI " << kfi);
  CHECK(kfi < kf);
}

// Not run by default: prints the observer's signals once a second (SFDI_SCENARIO=name).
TEST_CASE("sfdi dump signals", "[.debug]") {
  const char* name = std::getenv("SFDI_SCENARIO");
  REQUIRE(name != nullptr);
  const harness::Result r = harness::run_scenario(scenario(name));
  const harness::Table& d = r.signals.at("diagnosis_sfdi");
  const std::vector<double> t = d.column("t_s");
  for (std::size_t k = 0; k < t.size(); k += 200) {
    std::cout << t[k];
    for (const char* g : {"weighted.", "residual."}) {
      for (const char* c : {"airspeed", "alpha", "beta", "p", "q", "r", "ax", "ay", "az"}) {
        std::cout << " " << d.column(std::string(g) + c)[k];
      }
      std::cout << " |";
    }
    std::cout << " armed " << d.column("armed")[k] << " valid " << d.column("valid")[k] << " div "
              << d.column("diverged")[k] << "\n";
  }
}
