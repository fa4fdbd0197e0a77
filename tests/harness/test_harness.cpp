// SPDX-License-Identifier: MIT
// The harness as a user's integration test would use it: run a scenario with overrides, read
// the summary and the signals, and rely on it being deterministic.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include "app/harness/harness.h"

using namespace fdisim;

namespace {
std::string scenario(const char* name) {
  return std::string(FDISIM_SOURCE_DIR) + "/deploy/scenarios/" + name;
}
}  // namespace

SCENARIO("the harness runs the default scenario and returns summary and signals") {
  const harness::Result a = harness::run_scenario(scenario("straight-and-level.yaml"));
  const harness::Result b = harness::run_scenario(scenario("straight-and-level.yaml"));
  CHECK(a.run.fingerprint == b.run.fingerprint);
  CHECK(a.summary_json.find("\"fingerprint\"") != std::string::npos);
  REQUIRE(a.signals.count("aircraft_state") == 1);
  const std::vector<double> h = a.signals.at("aircraft_state").column("altitude_m");
  CHECK(h.size() == 15001);  // 300 s at the recorder's 50 Hz, both ends included
  const auto [lo, hi] = std::minmax_element(h.begin(), h.end());
  CHECK(*hi - *lo < 2.0);
  CHECK(a.signals.at("sensor_readings").column("gyro_p_radps").size() == 15001);
  CHECK_THROWS_WITH(a.signals.at("aircraft_state").column("altitude"),
                    Catch::Contains("no column 'altitude'") && Catch::Contains("altitude_m"));
}

SCENARIO("overrides change the run they name and nothing else") {
  harness::Overrides seed;
  seed.seed = 7;
  seed.duration_s = 30.0;
  seed.record = false;
  harness::Overrides same_seed = seed;
  same_seed.seed = 1;
  const harness::Result r7 = harness::run_scenario(scenario("straight-and-level.yaml"), seed);
  const harness::Result r1 = harness::run_scenario(scenario("straight-and-level.yaml"), same_seed);
  CHECK(r7.run.steps == 6000);
  CHECK(r7.signals.empty());
  CHECK(r7.run.fingerprint != r1.run.fingerprint);

  harness::Overrides fault;
  fault.faults.push_back({0, 100.0, 150.0});
  fault.duration_s = 160.0;
  const harness::Result moved = harness::run_scenario(scenario("stuck-elevator.yaml"), fault);
  REQUIRE(moved.scenario.faults.size() == 1);
  CHECK(moved.scenario.faults[0].start_ns == 100'000'000'000);
  const std::vector<double> faulty = moved.signals.at("fault_truth").column("elevator1_faulty");
  const std::vector<double> t = moved.signals.at("fault_truth").column("t_s");
  for (std::size_t i = 0; i < t.size(); ++i) {
    INFO("t = " << t[i]);
    CHECK(faulty[i] == ((t[i] >= 100.0 && t[i] < 150.0) ? 1.0 : 0.0));
  }
}

SCENARIO("bad overrides are refused with what was wrong") {
  harness::Overrides o;
  o.faults.push_back({3, 1.0, {}});
  CHECK_THROWS_WITH(harness::run_scenario(scenario("stuck-elevator.yaml"), o),
                    Catch::Contains("faults[3]") && Catch::Contains("has 1 faults"));
  harness::Overrides d;
  d.duration_s = 1.0001;
  CHECK_THROWS_WITH(harness::run_scenario(scenario("straight-and-level.yaml"), d),
                    Catch::Contains("whole number of base steps"));
}
