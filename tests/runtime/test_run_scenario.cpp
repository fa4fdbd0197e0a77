// SPDX-License-Identifier: MIT
// Whole scenarios in one process, without middleware: the flight holds its reference, with
// and without a stuck surface, and a run is reproducible to the bit.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "app/run/simulation.h"
#include "config/scenario.h"

using namespace fdisim;

namespace {

config::Scenario scenario(const std::string& file) {
  return config::load_scenario(std::string(FDISIM_SOURCE_DIR) + "/deploy/scenarios/" + file);
}

RunResult run(const config::Scenario& s) {
  RunOptions options;  // recorder keeps its metrics, writes no files
  return run_in_process(s, options);
}

}  // namespace

SCENARIO("the default scenario flies straight and level for 300 s") {
  const config::Scenario s = scenario("straight-and-level.yaml");
  REQUIRE(s.steps() == 60000);
  const RunResult r = run(s);
  REQUIRE(r.has_metrics);
  INFO("max |dh| " << r.metrics.max_abs_altitude_error_m << " m, max |dV| "
                   << r.metrics.max_abs_airspeed_error_mps << " m/s");
  CHECK(r.steps == 60000);
  CHECK(r.metrics.samples > 10000);
  CHECK(r.metrics.max_abs_altitude_error_m < 3.0);
  CHECK(r.metrics.max_abs_airspeed_error_mps < 1.0);
  CHECK(r.metrics.max_abs_bank_rad < 5.0 * M_PI / 180.0);
}

SCENARIO("a surface stuck at 2 deg is compensated by the others") {
  for (const char* surface : {"aileron1", "aileron2", "elevator1", "elevator2", "rudder"}) {
    config::Scenario s = scenario("straight-and-level.yaml");
    config::FaultSpec f;
    f.surface = surface;
    f.surface_fault.angle_rad = 2.0 * M_PI / 180.0;
    f.start_ns = 0;  // from the start: the 20 s transient covers the fault's own transient
    s.faults = {f};
    const RunResult r = run(s);
    INFO(surface << ": max |dh| " << r.metrics.max_abs_altitude_error_m << " m, max |dV| "
                 << r.metrics.max_abs_airspeed_error_mps << " m/s");
    CHECK(r.metrics.max_abs_altitude_error_m < 3.0);
    CHECK(r.metrics.max_abs_airspeed_error_mps < 1.0);
  }
}

SCENARIO("the shipped stuck-elevator scenario keeps flying through the fault") {
  const RunResult r = run(scenario("stuck-elevator.yaml"));
  CHECK(r.metrics.max_abs_altitude_error_m < 3.0);
  CHECK(r.metrics.max_abs_airspeed_error_mps < 1.0);
}

SCENARIO("two runs of one scenario give the same fingerprint") {
  const config::Scenario s = scenario("stuck-elevator.yaml");
  const RunResult a = run(s);
  const RunResult b = run(s);
  CHECK(a.fingerprint == b.fingerprint);
  WHEN("the seed changes") {
    config::Scenario other = s;
    other.seed = s.seed + 1;
    THEN("the fingerprint changes") { CHECK(run(other).fingerprint != a.fingerprint); }
  }
}
