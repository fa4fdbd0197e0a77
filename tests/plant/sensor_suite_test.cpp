// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <cmath>

#include "plant/sensor_suite.h"
#include "plant_test_util.h"

using namespace fdisim::plant;
using namespace fdisim::model;
using namespace fdisim::numerics;

namespace {

AircraftPlant::Output some_truth() {
  AircraftPlant::Output t;
  t.step = 17;
  t.state.position_N_m = Eigen::Vector3d(10.0, -4.0, -123.0);
  t.state.omega_B_radps = Eigen::Vector3d(0.1, -0.2, 0.3);
  t.specific_force_B_mps2 = Eigen::Vector3d(0.7, 0.1, -9.7);
  t.air.airspeed_mps = 29.5;
  t.air.alpha_rad = 0.08;
  t.air.beta_rad = -0.01;
  t.euler_rad = Eigen::Vector3d(0.2, 0.08, -1.1);
  return t;
}

}  // namespace

SCENARIO("Sensors with noise off read the truth exactly", "[plant][sensors]") {
  GIVEN("a sensor suite with noise disabled") {
    SensorSuite::Params p;
    p.noise_enabled = false;
    SensorSuite sensors(p);
    const AircraftPlant::Output t = some_truth();
    WHEN("it reads a state") {
      const SensorReadings r = sensors.step(t);
      THEN("every channel equals its true value") {
        CHECK(r.gyro_B_radps == t.state.omega_B_radps);
        CHECK(r.accel_B_mps2 == t.specific_force_B_mps2);
        CHECK(r.airspeed_mps == t.air.airspeed_mps);
        CHECK(r.alpha_rad == t.air.alpha_rad);
        CHECK(r.beta_rad == t.air.beta_rad);
        CHECK(r.euler_rad == t.euler_rad);
        CHECK(r.altitude_m == 123.0);
      }
    }
  }
}

SCENARIO("Sensors with noise on have the configured sigmas", "[plant][sensors]") {
  GIVEN("a sensor suite with distinct sigmas per channel") {
    SensorSuite::Params p;
    p.seed = derive_seed(3, "sensors");
    p.noise.gyro_radps = 0.08;
    p.noise.accel_mps2 = 0.1;
    p.noise.airspeed_mps = 5.0;
    p.noise.alpha_rad = 0.049;
    p.noise.beta_rad = 0.03;
    p.noise.attitude_rad = 0.005;
    p.noise.altitude_m = 0.5;
    SensorSuite sensors(p);
    const AircraftPlant::Output t = some_truth();

    WHEN("it reads the same state 100000 times") {
      constexpr int kN = 100'000;
      Eigen::Matrix<double, 13, 1> sum = Eigen::Matrix<double, 13, 1>::Zero();
      Eigen::Matrix<double, 13, 1> sum_sq = sum;
      for (int i = 0; i < kN; ++i) {
        const SensorReadings r = sensors.step(t);
        Eigen::Matrix<double, 13, 1> e;
        e << r.gyro_B_radps - t.state.omega_B_radps, r.accel_B_mps2 - t.specific_force_B_mps2,
            r.airspeed_mps - t.air.airspeed_mps, r.alpha_rad - t.air.alpha_rad,
            r.beta_rad - t.air.beta_rad, r.euler_rad - t.euler_rad, r.altitude_m - 123.0;
        sum += e;
        sum_sq += e.cwiseProduct(e);
      }
      Eigen::Matrix<double, 13, 1> sigma;
      sigma << 0.08, 0.08, 0.08, 0.1, 0.1, 0.1, 5.0, 0.049, 0.03, 0.005, 0.005, 0.005, 0.5;
      THEN("each channel's error has mean ~0 and standard deviation within 2 % of sigma") {
        // Standard error of a sample sigma: sigma / sqrt(2 n) = 0.22 %; of the mean sigma/316.
        for (int c = 0; c < 13; ++c) {
          INFO("channel " << c);
          const double mean = sum[c] / kN;
          const double sd = std::sqrt(sum_sq[c] / kN - mean * mean);
          CHECK(std::abs(mean) < 5.0 * sigma[c] / std::sqrt(static_cast<double>(kN)));
          CHECK(sd == Approx(sigma[c]).epsilon(0.02));
        }
      }
    }

    WHEN("one reading is taken") {
      const SensorReadings r = sensors.step(t);
      THEN(
          "the draws follow the documented order: gyro, accel, airspeed, alpha, beta, attitude, "
          "altitude") {
        RandomStream rng(p.seed);
        CHECK(r.gyro_B_radps.x() == t.state.omega_B_radps.x() + 0.08 * rng.normal());
        CHECK(r.gyro_B_radps.y() == t.state.omega_B_radps.y() + 0.08 * rng.normal());
        CHECK(r.gyro_B_radps.z() == t.state.omega_B_radps.z() + 0.08 * rng.normal());
        for (int i = 0; i < 3; ++i) {
          CHECK(r.accel_B_mps2[i] == t.specific_force_B_mps2[i] + 0.1 * rng.normal());
        }
        CHECK(r.airspeed_mps == t.air.airspeed_mps + 5.0 * rng.normal());
        CHECK(r.alpha_rad == t.air.alpha_rad + 0.049 * rng.normal());
        CHECK(r.beta_rad == t.air.beta_rad + 0.03 * rng.normal());
        for (int i = 0; i < 3; ++i) CHECK(r.euler_rad[i] == t.euler_rad[i] + 0.005 * rng.normal());
        CHECK(r.altitude_m == 123.0 + 0.5 * rng.normal());
      }
    }
  }

  GIVEN("a heading just below +180 deg and large attitude noise") {
    SensorSuite::Params p;
    p.noise.attitude_rad = 0.05;
    SensorSuite sensors(p);
    AircraftPlant::Output t = some_truth();
    t.euler_rad.z() = test::kPi - 1e-3;
    THEN("every yaw reading stays in (-pi, pi], some wrapping to negative values") {
      int wrapped = 0;
      for (int i = 0; i < 1000; ++i) {
        const double yaw = sensors.step(t).euler_rad.z();
        REQUIRE(yaw > -test::kPi);
        REQUIRE(yaw <= test::kPi);
        if (yaw < 0.0) ++wrapped;
      }
      CHECK(wrapped > 300);
    }
  }
}

SCENARIO("Sensor noise sigmas are validated", "[plant][sensors][validation]") {
  SensorSuite::Params p;
  p.noise.beta_rad = -0.1;
  CHECK_THROWS_WITH(SensorSuite(p), Catch::Contains("beta_rad") && Catch::Contains("-0.1"));
}
