// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "plant/aircraft_plant.h"
#include "plant/random.h"

namespace fdisim::plant {

/// Noise standard deviations. Defaults: SMAC-FDI Table 1 where it gives one (gyros, pitot,
/// flow vanes); the others are typical small-UAV values, documented in the scenario reference.
struct SensorNoise {
  double gyro_radps = 0.08;       ///< Table 1
  double accel_mps2 = 0.1;        ///< not in the paper: MEMS accelerometer, 0.1 m/s^2
  double airspeed_mps = 5.0;      ///< Table 1 (pitot tube)
  double alpha_rad = 0.049;       ///< Table 1 (flow vane)
  double beta_rad = 0.049;        ///< Table 1 (flow vane)
  double attitude_rad = 0.005;    ///< not in the paper: AHRS attitude, about 0.3 deg
  double altitude_m = 0.5;        ///< not in the paper: baro/GPS altitude
};

/// One step of sensor readings.
struct SensorReadings {
  Eigen::Vector3d gyro_B_radps = Eigen::Vector3d::Zero();   ///< p, q, r [rad/s]
  Eigen::Vector3d accel_B_mps2 = Eigen::Vector3d::Zero();   ///< specific force, B [m/s^2]
  double airspeed_mps = 0.0;                                ///< [m/s]
  double alpha_rad = 0.0;                                   ///< [rad]
  double beta_rad = 0.0;                                    ///< [rad]
  Eigen::Vector3d euler_rad = Eigen::Vector3d::Zero();      ///< roll, pitch, yaw [rad], yaw wrapped to (-pi, pi]
  double altitude_m = 0.0;                                  ///< [m]
};

/// Ideal sensors plus white Gaussian noise. Draw order per step is fixed (gyro x, y, z,
/// accel x, y, z, airspeed, alpha, beta, roll, pitch, yaw, altitude) so a seed fixes the run.
class SensorSuite {
 public:
  struct Params {
    bool noise_enabled = true;
    SensorNoise noise;
    std::uint64_t seed = 0;
  };

  explicit SensorSuite(const Params& params);  // validates sigmas >= 0

  SensorReadings step(const AircraftPlant::Output& truth);

 private:
  Params params_;
  RandomStream rng_;
};

}  // namespace fdisim::plant
