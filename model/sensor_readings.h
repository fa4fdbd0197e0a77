// SPDX-License-Identifier: MIT
// What sensors measure, as every layer sees it: the channels, their noise levels and one
// step of readings. The truth sensor suite (plant/sensor_suite.h) produces them; diagnosers
// read them and design their filters from the noise levels.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

#include <Eigen/Core>

#include "fields/field.h"

namespace fdisim::model {

enum class SensorChannel : std::uint8_t {
  airspeed = 0,  ///< pitot [m/s]
  alpha,         ///< flow vane, angle of attack [rad]
  beta,          ///< flow vane, sideslip [rad]
  p,             ///< roll-rate gyro [rad/s]
  q,             ///< pitch-rate gyro [rad/s]
  r,             ///< yaw-rate gyro [rad/s]
  ax,            ///< accelerometer x, specific force [m/s^2]
  ay,            ///< accelerometer y [m/s^2]
  az,            ///< accelerometer z [m/s^2]
  roll,          ///< attitude [rad]
  pitch,         ///< attitude [rad]
  yaw,           ///< attitude [rad], wrapped to (-pi, pi]
  altitude,      ///< [m]
};
inline constexpr int kSensorChannelCount = 13;
/// Redundant sensors a suite may have besides the primary ones.
inline constexpr int kMaxExtraSensors = 8;
/// Primary plus redundant sensors.
inline constexpr int kMaxSensors = kSensorChannelCount + kMaxExtraSensors;

/// The channel names, fixed: "airspeed", "alpha", "beta", "p", "q", "r", "ax", "ay", "az",
/// "roll", "pitch", "yaw", "altitude".
inline constexpr std::array<std::string_view, kSensorChannelCount> kSensorChannelNames = {
    "airspeed", "alpha", "beta", "p",     "q",   "r",       "ax",
    "ay",       "az",    "roll", "pitch", "yaw", "altitude"};

/// What a faulty sensor does. `none` only appears in ground truth. Codes are published.
inline const char* sensor_channel_unit(SensorChannel channel) {
  constexpr const char* kUnits[] = {"mps",  "rad",  "rad", "radps", "radps", "radps", "mps2",
                                    "mps2", "mps2", "rad", "rad",   "rad",   "m"};
  return kUnits[static_cast<std::size_t>(channel)];
}

/// Noise standard deviations. Defaults: SMAC-FDI Table 1 where it gives one (gyros, pitot,
/// flow vanes); the others are typical small-UAV values, documented in the scenario reference.
struct SensorNoise {
  double gyro_radps = 0.08;     ///< Table 1
  double accel_mps2 = 0.1;      ///< not in the paper: MEMS accelerometer, 0.1 m/s^2
  double airspeed_mps = 5.0;    ///< Table 1 (pitot tube)
  double alpha_rad = 0.049;     ///< Table 1 (flow vane)
  double beta_rad = 0.049;      ///< Table 1 (flow vane)
  double attitude_rad = 0.005;  ///< not in the paper: AHRS attitude, about 0.3 deg
  double altitude_m = 0.5;      ///< not in the paper: baro/GPS altitude
};

template <class V>
void visit_fields(V& v, SensorNoise& n) {
  const fields::Range r = fields::non_negative();
  v.field({"gyro_radps", "rad/s", "rate gyros (SMAC-FDI Table 1)", r}, n.gyro_radps);
  v.field({"accel_mps2", "m/s^2", "accelerometers (not in the paper: a MEMS part)", r},
          n.accel_mps2);
  v.field({"airspeed_mps", "m/s", "pitot tube (Table 1)", r}, n.airspeed_mps);
  v.field({"alpha_rad", "rad", "flow vane (Table 1)", r}, n.alpha_rad);
  v.field({"beta_rad", "rad", "flow vane (Table 1)", r}, n.beta_rad);
  v.field({"attitude_rad", "rad", "AHRS roll, pitch, yaw (not in the paper: about 0.3 deg)", r},
          n.attitude_rad);
  v.field({"altitude_m", "m", "baro/GPS altitude (not in the paper)", r}, n.altitude_m);
}

/// One step of sensor readings.
struct SensorReadings {
  Eigen::Vector3d gyro_B_radps = Eigen::Vector3d::Zero();  ///< p, q, r [rad/s]
  Eigen::Vector3d accel_B_mps2 = Eigen::Vector3d::Zero();  ///< specific force, B [m/s^2]
  double airspeed_mps = 0.0;                               ///< [m/s]
  double alpha_rad = 0.0;                                  ///< [rad]
  double beta_rad = 0.0;                                   ///< [rad]
  Eigen::Vector3d euler_rad =
      Eigen::Vector3d::Zero();  ///< roll, pitch, yaw [rad], yaw wrapped to (-pi, pi]
  double altitude_m = 0.0;      ///< [m]
  /// Redundant sensors, in the order of SensorSuite::Params::extra [SI unit of each channel].
  int extra_count = 0;
  std::array<double, kMaxExtraSensors> extra_value{};
};

/// The value of one channel in a set of readings (SI), and setting it.
double channel_value(const SensorReadings& r, SensorChannel channel);
void set_channel_value(SensorReadings& r, SensorChannel channel, double value);

}  // namespace fdisim::model
