// SPDX-License-Identifier: MIT
// Whole scenarios with sensor faults, redundant sensors, fault events (and the default
// scenario's fingerprint, which they must not change), in one process.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "app/run/simulation.h"
#include "config/scenario.h"
#include "tests/support/scenario_files.h"

using namespace fdisim;

namespace {

config::Scenario scenario(const std::string& name) {
  return config::load_scenario(testing::scenario_file(name));
}

struct TempDir {
  std::filesystem::path path;
  TempDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "fdisim-pf-XXXXXX").string();
    REQUIRE(mkdtemp(pattern.data()) != nullptr);
    path = pattern;
  }
  ~TempDir() { std::filesystem::remove_all(path); }
};

std::vector<std::string> lines_of(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

}  // namespace

SCENARIO("the default scenario keeps its fingerprint") {
  // A regression anchor for the whole team: no wind, no sensor faults, no redundant sensors
  // and no faults must leave every published sample (and the run id) as they were.
  RunOptions options;
  const RunResult r = run_in_process(scenario("straight-and-level"), options);
  // cc0935380bd2e70f since the default autopilot runs at 50 Hz (53d014c0a2b29ca6 at 200 Hz;
  // 30fd9ff1a7beeaef before the digest zeroed its CDR buffer's padding bytes).
  CHECK(r.fingerprint == 0xcc0935380bd2e70full);
}

SCENARIO("sensor faults and redundant gyros are recorded with their ground truth") {
  const TempDir dir;
  RunOptions options;
  options.record_dir = dir.path.string();
  const RunResult r = run_in_process(scenario("redundant-gyros"), options);
  CHECK(r.metrics.max_abs_altitude_error_m < 3.0);  // the faults are on redundant gyros only

  const std::vector<std::string> events = lines_of(dir.path / "fault_events.csv");
  REQUIRE(events.size() == 3);
  CHECK(events[0] == "t_s,step,fault_index,target_type,target,kind,event");
  CHECK(events[1] == "4.5,900,0,sensor,p2,signal,began");
  CHECK(events[2] == "30,6000,1,sensor,r2,hard_failure,began");

  const std::vector<std::string> redundant = lines_of(dir.path / "redundant_sensor_readings.csv");
  REQUIRE(redundant.size() > 100);
  CHECK(redundant[0] == "t_s,step,p2_radps,r2_radps");
  // Rupp's h_f(t) = 0.5 + 0.5 sin(2t) replaces p2 from 4.5 s: at t = 10 s exactly.
  for (const std::string& line : redundant) {
    if (line.rfind("10,2000,", 0) != 0) continue;
    std::stringstream fields(line.substr(8));
    double p2 = 0.0;
    fields >> p2;
    CHECK(p2 == Approx(0.5 + 0.5 * std::sin(20.0)).epsilon(1e-12));
  }
  const std::vector<std::string> truth = lines_of(dir.path / "sensor_fault_truth.csv");
  REQUIRE(truth.size() > 100);
  CHECK_THAT(truth[0], Catch::Contains("p2_fault_kind,r2_fault_kind,airspeed_fault_error"));
}

SCENARIO("the sensor-fault catalogue flies through its faults") {
  const RunResult r = run_in_process(scenario("sensor-faults"), RunOptions{});
  // The last fault, an endless altitude drift of 0.5 m/s from 210 s, takes the aircraft
  // 15 m down by the end; the others hardly move it.
  CHECK(r.metrics.max_abs_altitude_error_m < 20.0);
  CHECK(r.metrics.max_abs_airspeed_error_mps < 3.0);
}

SCENARIO("the SFDI gust is flown through and recorded on the wind topic") {
  const TempDir dir;
  RunOptions options;
  options.record_dir = dir.path.string();
  const RunResult r = run_in_process(scenario("wind-gust-sfdi"), options);
  CHECK(r.metrics.max_abs_altitude_error_m < 10.0);
  CHECK(r.metrics.max_abs_airspeed_error_mps < 8.0);
  const std::vector<std::string> wind = lines_of(dir.path / "wind.csv");
  REQUIRE(wind.size() > 100);
  CHECK(wind[0].rfind("t_s,step,wind_north_mps,wind_east_mps,wind_down_mps,gust_north_mps", 0) ==
        0);
  bool seen = false;
  for (const std::string& line : wind) {
    if (line.rfind("20,4000,", 0) != 0) continue;  // 10 s after the gust began: held at its peak
    std::stringstream fields(line);
    std::vector<double> v;
    for (std::string cell; std::getline(fields, cell, ',');) v.push_back(std::stod(cell));
    const double gust_norm = std::sqrt(v[5] * v[5] + v[6] * v[6] + v[7] * v[7]);
    CHECK(gust_norm == Approx(std::sqrt(3.5 * 3.5 + 3.5 * 3.5 + 3.0 * 3.0)).epsilon(1e-9));
    seen = true;
  }
  CHECK(seen);
}

SCENARIO("the Rupp aircraft trims and flies straight and level") {
  const RunResult r = run_in_process(scenario("rupp-straight-and-level"), RunOptions{});
  INFO("max |dh| " << r.metrics.max_abs_altitude_error_m << " m, max |dV| "
                   << r.metrics.max_abs_airspeed_error_mps << " m/s");
  // Trim at Rupp's set point: u = 38.3988, w = 1.08312 m/s (sec. 3.5).
  CHECK(r.trim.state.velocity_B_mps.x() == Approx(38.3988).epsilon(1e-3));
  CHECK(r.trim.state.velocity_B_mps.z() == Approx(1.08312).epsilon(1e-2));
  CHECK(r.metrics.max_abs_altitude_error_m < 1.0);
  CHECK(r.metrics.max_abs_airspeed_error_mps < 1.0);
  CHECK(r.metrics.max_abs_bank_rad < 5.0 * M_PI / 180.0);
}

SCENARIO("redundant surfaces: three elevators with one locked, and the MMAE set-up") {
  for (const char* name : {"rupp-mrac-elevators", "rupp-mmae-redundant"}) {
    const RunResult r = run_in_process(scenario(name), RunOptions{});
    INFO(name << ": max |dh| " << r.metrics.max_abs_altitude_error_m);
    CHECK(r.metrics.max_abs_altitude_error_m < 2.0);
    CHECK(r.metrics.max_abs_airspeed_error_mps < 1.0);
  }
}
