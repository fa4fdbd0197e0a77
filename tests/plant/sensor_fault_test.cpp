// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "plant/fault_events.h"
#include "plant/sensor_suite.h"

using namespace fdisim::plant;
using namespace fdisim::model;
using namespace fdisim::numerics;

namespace {

constexpr std::int64_t kDt_ns = 5'000'000;  // 200 Hz

AircraftPlant::Output truth_at(std::int64_t k) {
  AircraftPlant::Output t;
  t.step = k;
  t.state.position_N_m = Eigen::Vector3d(0.0, 0.0, -100.0 - 0.01 * static_cast<double>(k));
  t.state.omega_B_radps = Eigen::Vector3d(0.1, -0.2, 0.3);
  t.specific_force_B_mps2 = Eigen::Vector3d(0.7, 0.1, -9.7);
  t.air.airspeed_mps = 30.0;
  t.air.alpha_rad = 0.05;
  t.air.beta_rad = 0.0;
  t.euler_rad = Eigen::Vector3d(0.0, 0.05, 3.1);
  return t;
}

SensorSuite::Params quiet() {
  SensorSuite::Params p;
  p.noise_enabled = false;
  p.dt_ns = kDt_ns;
  return p;
}

SensorFault fault(SensorChannel c, SensorFaultKind kind, std::int64_t start, std::int64_t end) {
  SensorFault f;
  f.sensor = static_cast<int>(c);
  f.kind = kind;
  f.start_step = start;
  f.end_step = end;
  return f;
}

// Readings of channel c over steps 0..n-1.
std::vector<double> run(SensorSuite& s, SensorChannel c, int n) {
  std::vector<double> y;
  for (int k = 0; k < n; ++k) y.push_back(channel_value(s.step(truth_at(k)), c));
  return y;
}

}  // namespace

TEST_CASE("Channel names are the fixed list diagnosers isolate to", "[plant][sensor_faults]") {
  const std::vector<std::string> expected = {"airspeed", "alpha", "beta",    "p",  "q",
                                             "r",        "ax",    "ay",      "az", "roll",
                                             "pitch",    "yaw",   "altitude"};
  REQUIRE(kSensorChannelNames.size() == expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    CHECK(std::string(kSensorChannelNames[i]) == expected[i]);
    CHECK(sensor_index({}, expected[i]) == static_cast<int>(i));
  }
  CHECK(sensor_index({}, "gyro") == -1);
}

TEST_CASE("A bias fault adds its value over its window only", "[plant][sensor_faults]") {
  SensorSuite::Params p = quiet();
  SensorFault f = fault(SensorChannel::az, SensorFaultKind::bias, 10, 20);
  f.value = 1.0;  // SFDI Fig. 4: 1 m/s^2 step on a_z
  p.faults = {f};
  SensorSuite s(p);
  const std::vector<double> y = run(s, SensorChannel::az, 30);
  CHECK(y[9] == -9.7);
  CHECK(y[10] == -9.7 + 1.0);
  CHECK(y[19] == -9.7 + 1.0);
  CHECK(y[20] == -9.7);
}

TEST_CASE("A drift fault ramps from zero at its start", "[plant][sensor_faults]") {
  SensorSuite::Params p = quiet();
  SensorFault f = fault(SensorChannel::p, SensorFaultKind::drift, 100, INT64_MAX);
  f.rate_per_s = 2.0 * 3.14159265358979323846 / 180.0;  // SFDI Fig. 3: 2 deg/s^2
  p.faults = {f};
  SensorSuite s(p);
  const std::vector<double> y = run(s, SensorChannel::p, 400);
  CHECK(y[99] == 0.1);
  CHECK(y[100] == 0.1);
  CHECK(y[300] == Approx(0.1 + f.rate_per_s * 1.0).epsilon(1e-12));  // 200 steps = 1 s
  CHECK(s.fault_truth().kind[3] == SensorFaultKind::drift);
  CHECK(s.fault_truth().error[3] == Approx(f.rate_per_s * 299 * 0.005).epsilon(1e-12));
}

TEST_CASE("A stuck sensor holds its last output before the fault, noise included",
          "[plant][sensor_faults]") {
  SensorSuite::Params p;
  p.seed = 5;
  p.dt_ns = kDt_ns;
  p.faults = {fault(SensorChannel::q, SensorFaultKind::stuck, 50, 80)};
  SensorSuite s(p);
  const std::vector<double> y = run(s, SensorChannel::q, 100);
  for (int k = 50; k < 80; ++k) CHECK(y[static_cast<std::size_t>(k)] == y[49]);
  CHECK(y[80] != y[49]);  // noisy again
  // The primary noise stream is untouched by the fault: same as a healthy suite after it.
  SensorSuite::Params healthy_params = p;
  healthy_params.faults.clear();
  SensorSuite healthy(healthy_params);
  const std::vector<double> h = run(healthy, SensorChannel::q, 100);
  CHECK(y[49] == h[49]);
  CHECK(y[80] == h[80]);
}

TEST_CASE("A stuck fault from step 0 holds the first healthy reading", "[plant][sensor_faults]") {
  SensorSuite::Params p = quiet();
  p.faults = {fault(SensorChannel::altitude, SensorFaultKind::stuck, 0, INT64_MAX)};
  SensorSuite s(p);
  const std::vector<double> y = run(s, SensorChannel::altitude, 50);
  CHECK(y[0] == 100.0);
  CHECK(y[49] == 100.0);  // the true altitude has moved 0.49 m
}

TEST_CASE("A hard failure outputs zero-mean white noise of its sigma", "[plant][sensor_faults]") {
  SensorSuite::Params p = quiet();
  SensorFault f = fault(SensorChannel::r, SensorFaultKind::hard_failure, 0, INT64_MAX);
  f.sigma = 0.08;
  p.faults = {f};
  p.fault_seed = derive_seed(1, "sensors/faults");
  SensorSuite s(p);
  const int n = 20000;
  const std::vector<double> y = run(s, SensorChannel::r, n);
  double mean = 0.0, sq = 0.0, lag1 = 0.0;
  for (int k = 0; k < n; ++k) {
    mean += y[static_cast<std::size_t>(k)];
    sq += y[static_cast<std::size_t>(k)] * y[static_cast<std::size_t>(k)];
    if (k > 0) lag1 += y[static_cast<std::size_t>(k)] * y[static_cast<std::size_t>(k - 1)];
  }
  mean /= n;
  const double sigma = std::sqrt(sq / n - mean * mean);
  CHECK(std::abs(mean) < 4.0 * 0.08 / std::sqrt(n));  // the true rate 0.3 is gone
  CHECK(sigma == Approx(0.08).epsilon(0.03));
  CHECK(std::abs(lag1 / n) / (sigma * sigma) < 0.05);  // white
}

TEST_CASE("Signal faults: additive, and Rupp's replacing 0.5 + 0.5 sin(2t)",
          "[plant][sensor_faults]") {
  SensorSuite::Params p = quiet();
  SensorFault add = fault(SensorChannel::ax, SensorFaultKind::signal, 0, 1000);
  add.offset = 0.2;
  add.amplitude = 0.1;
  add.omega_radps = 3.0;
  add.phase_rad = 0.5;
  SensorFault rupp = fault(SensorChannel::p, SensorFaultKind::signal, 900, INT64_MAX);
  rupp.offset = 0.5;
  rupp.amplitude = 0.5;
  rupp.omega_radps = 2.0;
  rupp.mode = SignalMode::replace;
  p.faults = {add, rupp};
  SensorSuite s(p);
  for (int k = 0; k < 1200; ++k) {
    const SensorReadings r = s.step(truth_at(k));
    const double t = k * 0.005;
    if (k < 1000) {
      CHECK(r.accel_B_mps2.x() == Approx(0.7 + 0.2 + 0.1 * std::sin(3.0 * t + 0.5)).epsilon(1e-12));
    } else {
      CHECK(r.accel_B_mps2.x() == 0.7);
    }
    if (k >= 900) {
      CHECK(r.gyro_B_radps.x() == Approx(0.5 + 0.5 * std::sin(2.0 * t)).epsilon(1e-12));
    } else {
      CHECK(r.gyro_B_radps.x() == 0.1);
    }
  }
}

TEST_CASE("Yaw readings are wrapped after the fault", "[plant][sensor_faults]") {
  SensorSuite::Params p = quiet();
  SensorFault f = fault(SensorChannel::yaw, SensorFaultKind::bias, 0, INT64_MAX);
  f.value = 0.2;  // 3.1 + 0.2 > pi
  p.faults = {f};
  SensorSuite s(p);
  const double yaw = s.step(truth_at(0)).euler_rad.z();
  CHECK(yaw == Approx(3.3 - 2.0 * 3.14159265358979323846).epsilon(1e-12));
}

TEST_CASE("Redundant sensors have their own noise and faults; the primary ones are unchanged",
          "[plant][sensor_faults]") {
  SensorSuite::Params base;
  base.seed = derive_seed(1, "sensors");
  base.dt_ns = kDt_ns;
  SensorSuite::Params p = base;
  p.extra = {ExtraSensor{"p2", SensorChannel::p, 0.02, derive_seed(1, "sensors/p2")},
             ExtraSensor{"r2", SensorChannel::r, 0.0, derive_seed(1, "sensors/r2")}};
  SensorFault f;
  f.sensor = kSensorChannelCount + 1;  // r2
  f.kind = SensorFaultKind::bias;
  f.value = 0.5;
  f.start_step = 10;
  p.faults = {f};
  SensorSuite plain(base), redundant(p);
  double sq = 0.0;
  const int n = 5000;
  for (int k = 0; k < n; ++k) {
    const SensorReadings a = plain.step(truth_at(k));
    const SensorReadings b = redundant.step(truth_at(k));
    REQUIRE(a.gyro_B_radps == b.gyro_B_radps);  // primary draws unchanged
    REQUIRE(b.extra_count == 2);
    sq += (b.extra_value[0] - 0.1) * (b.extra_value[0] - 0.1);
    CHECK(b.extra_value[1] == (k >= 10 ? 0.3 + 0.5 : 0.3));
  }
  CHECK(std::sqrt(sq / n) == Approx(0.02).epsilon(0.05));
  CHECK(redundant.fault_truth().sensor_count == kSensorChannelCount + 2);
  CHECK(redundant.fault_truth().kind[kSensorChannelCount + 1] == SensorFaultKind::bias);
  CHECK(redundant.fault_truth().error[kSensorChannelCount + 1] == Approx(0.5));
  CHECK(redundant.fault_truth().active == 1);
  CHECK(sensor_index(p.extra, "r2") == kSensorChannelCount + 1);
}

TEST_CASE("Bad sensor fault parameters are refused with the field named",
          "[plant][sensor_faults]") {
  auto message_of = [](const SensorSuite::Params& p) {
    try {
      SensorSuite s(p);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  SensorSuite::Params p = quiet();
  p.faults = {fault(SensorChannel::p, SensorFaultKind::bias, 0, 10)};
  p.faults[0].sensor = kSensorChannelCount;  // no redundant sensor 0
  CHECK_THAT(message_of(p), Catch::Contains("sensors.faults[0].sensor"));
  p.faults = {fault(SensorChannel::p, SensorFaultKind::bias, 10, 10)};
  CHECK_THAT(message_of(p), Catch::Contains("end_step"));
  p.faults = {fault(SensorChannel::p, SensorFaultKind::bias, -1, 10)};
  CHECK_THAT(message_of(p), Catch::Contains("start_step"));
  p.faults = {fault(SensorChannel::p, SensorFaultKind::bias, 0, 10),
              fault(SensorChannel::p, SensorFaultKind::stuck, 5, 20)};
  CHECK_THAT(message_of(p), Catch::Contains("overlap"));
  p.faults = {fault(SensorChannel::p, SensorFaultKind::hard_failure, 0, 10)};
  p.faults[0].sigma = -1.0;
  CHECK_THAT(message_of(p), Catch::Contains("sigma"));
  p.faults.clear();
  p.extra = {ExtraSensor{"q", SensorChannel::q, 0.0, 1}};
  CHECK_THAT(message_of(p), Catch::Contains("sensors.extra[0].name"));
  p.extra = std::vector<ExtraSensor>(9, ExtraSensor{"x", SensorChannel::q, 0.0, 1});
  CHECK_THAT(message_of(p), Catch::Contains("at most 8"));
}

TEST_CASE("Fault events: each fault's begin and end at its steps, ended first",
          "[plant][fault_events]") {
  FaultEventSchedule::Params p;
  p.windows = {FaultWindow{0, FaultTarget::surface, 2, 1, 100, 200},
               FaultWindow{1, FaultTarget::sensor, 3, 1, 200, INT64_MAX}};
  FaultEventSchedule schedule(p);
  CHECK(schedule.step(99).empty());
  REQUIRE(schedule.step(100).size() == 1);
  CHECK(schedule.step(100)[0].began);
  const std::vector<FaultEvent> at200 = schedule.step(200);
  REQUIRE(at200.size() == 2);
  CHECK(at200[0].index == 0);
  CHECK_FALSE(at200[0].began);
  CHECK(at200[1].index == 1);
  CHECK(at200[1].target == FaultTarget::sensor);
  CHECK(at200[1].target_index == 3);
  CHECK(at200[1].began);
  CHECK(schedule.step(1000000).empty());

  FaultEventSchedule::Params crowded;
  for (int i = 0; i < 17; ++i) {
    crowded.windows.push_back(FaultWindow{i, FaultTarget::sensor, i, 1, 5, INT64_MAX});
  }
  CHECK_THROWS_AS(FaultEventSchedule(crowded), std::invalid_argument);
}

TEST_CASE("A copy of a suite in the middle of a stuck fault continues like the original",
          "[plant][sensor_faults]") {
  SensorSuite::Params p;
  p.seed = 9;
  p.dt_ns = kDt_ns;
  p.faults = {fault(SensorChannel::q, SensorFaultKind::stuck, 5, 50)};
  SensorSuite a(p);
  for (int k = 0; k < 10; ++k) a.step(truth_at(k));
  SensorSuite b = a;
  for (int k = 10; k < 60; ++k) {
    const SensorReadings ra = a.step(truth_at(k));
    const SensorReadings rb = b.step(truth_at(k));
    REQUIRE(ra.gyro_B_radps == rb.gyro_B_radps);
  }
}
