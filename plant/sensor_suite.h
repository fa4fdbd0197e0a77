// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "fields/field.h"
#include "plant/aircraft_plant.h"
#include "plant/random.h"
#include "plant/sensor_fault.h"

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
  Eigen::Vector3d gyro_B_radps = Eigen::Vector3d::Zero();   ///< p, q, r [rad/s]
  Eigen::Vector3d accel_B_mps2 = Eigen::Vector3d::Zero();   ///< specific force, B [m/s^2]
  double airspeed_mps = 0.0;                                ///< [m/s]
  double alpha_rad = 0.0;                                   ///< [rad]
  double beta_rad = 0.0;                                    ///< [rad]
  Eigen::Vector3d euler_rad = Eigen::Vector3d::Zero();      ///< roll, pitch, yaw [rad], yaw wrapped to (-pi, pi]
  double altitude_m = 0.0;                                  ///< [m]
  /// Redundant sensors, in the order of SensorSuite::Params::extra [SI unit of each channel].
  int extra_count = 0;
  std::array<double, kMaxExtraSensors> extra_value{};
};

/// The value of one channel in a set of readings (SI), and setting it.
double channel_value(const SensorReadings& r, SensorChannel channel);
void set_channel_value(SensorReadings& r, SensorChannel channel, double value);

/// A redundant sensor: a second (third, ...) measurement of one channel with its own noise
/// stream (Rupp sec. 3.5, two roll-rate and two yaw-rate gyros).
struct ExtraSensor {
  std::string name;  ///< unique, not a channel name; faults name it
  SensorChannel channel = SensorChannel::p;
  double sigma = 0.0;       ///< white noise standard deviation [SI unit of the channel]
  std::uint64_t seed = 0;   ///< its own stream (derive_seed(seed, "sensors/<name>"))
};

/// Ground truth of the sensor faults at one step, per sensor index (primary channels in
/// SensorChannel order, then the redundant sensors).
struct SensorFaultTruth {
  int sensor_count = kSensorChannelCount;  ///< 13 + number of redundant sensors
  std::array<SensorFaultKind, kMaxSensors> kind{};  ///< none when healthy
  /// The fault's effect on the output: faulty reading - the reading it would have given
  /// healthy (noise included) [SI]; 0 when healthy.
  std::array<double, kMaxSensors> error{};
  int active = 0;  ///< sensors with a fault at this step
};

/// Ideal sensors plus white Gaussian noise, redundant sensors, sensor faults.
///
/// Draw order per step is fixed (gyro x, y, z, accel x, y, z, airspeed, alpha, beta, roll,
/// pitch, yaw, altitude) on the primary stream `seed`, whatever the faults, so a seed fixes
/// the run and adding faults or redundant sensors leaves the primary noise unchanged. Each
/// redundant sensor draws one normal per step from its own stream; hard failures draw one
/// normal per failed sensor per step, in sensor order, from `fault_seed`.
///
/// Faults (plant/sensor_fault.h, at most one per sensor at a step) act on the noisy reading;
/// the step number is truth.step, t = k dt. Yaw readings are wrapped to (-pi, pi] last.
class SensorSuite {
 public:
  struct Params {
    bool noise_enabled = true;
    SensorNoise noise;
    std::uint64_t seed = 0;
    std::int64_t dt_ns = 5'000'000;      ///< base step [ns], for drift and signal faults
    std::vector<ExtraSensor> extra{};    ///< at most kMaxExtraSensors
    std::vector<SensorFault> faults{};   ///< windows on one sensor must not overlap
    std::uint64_t fault_seed = 0;        ///< stream of the hard-failure noise
  };

  explicit SensorSuite(const Params& params);  // validates; throws std::invalid_argument

  /// Readings of truth.step. Steps must not go backwards (stuck faults hold the last output).
  SensorReadings step(const AircraftPlant::Output& truth);

  /// Sensor-fault ground truth of the last step.
  const SensorFaultTruth& fault_truth() const { return truth_; }
  const Params& params() const { return params_; }
  /// Number of sensors: 13 primary + redundant.
  int sensor_count() const { return kSensorChannelCount + static_cast<int>(params_.extra.size()); }
  /// Channel of a sensor index.
  SensorChannel channel_of(int sensor) const;

 private:
  double apply_fault(int fault, int sensor, double healthy, std::int64_t k);

  Params params_;
  RandomStream rng_;
  std::vector<RandomStream> extra_rng_;
  RandomStream fault_rng_;
  SensorFaultTruth truth_;
  std::array<double, kMaxSensors> last_output_{};
  bool has_last_ = false;
  std::array<int, kMaxSensors> latched_;  // index of the stuck fault holding a value, or -1
  std::array<double, kMaxSensors> held_{};                 // its held value
};

/// Sensor index of a name: a channel name (kSensorChannelNames) or the name of a redundant
/// sensor; -1 if neither.
int sensor_index(const std::vector<ExtraSensor>& extra, std::string_view name);

}  // namespace fdisim::plant
