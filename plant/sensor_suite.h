// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "model/sensor_readings.h"
#include "numerics/random.h"
#include "plant/aircraft_plant.h"
#include "plant/sensor_fault.h"

namespace fdisim::plant {

/// A redundant sensor: a second (third, ...) measurement of one channel with its own noise
/// stream (Rupp sec. 3.5, two roll-rate and two yaw-rate gyros).
struct ExtraSensor {
  std::string name;  ///< unique, not a channel name; faults name it
  model::SensorChannel channel = model::SensorChannel::p;
  double sigma = 0.0;      ///< white noise standard deviation [SI unit of the channel]
  std::uint64_t seed = 0;  ///< its own stream (numerics::derive_seed(seed, "sensors/<name>"))
};

/// Ground truth of the sensor faults at one step, per sensor index (primary channels in
/// SensorChannel order, then the redundant sensors).
struct SensorFaultTruth {
  int sensor_count = model::kSensorChannelCount;           ///< 13 + number of redundant sensors
  std::array<SensorFaultKind, model::kMaxSensors> kind{};  ///< none when healthy
  /// The fault's effect on the output: faulty reading - the reading it would have given
  /// healthy (noise included) [SI]; 0 when healthy.
  std::array<double, model::kMaxSensors> error{};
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
    model::SensorNoise noise;
    std::uint64_t seed = 0;
    std::int64_t dt_ns = 5'000'000;     ///< base step [ns], for drift and signal faults
    std::vector<ExtraSensor> extra{};   ///< at most model::kMaxExtraSensors
    std::vector<SensorFault> faults{};  ///< windows on one sensor must not overlap
    std::uint64_t fault_seed = 0;       ///< stream of the hard-failure noise
  };

  explicit SensorSuite(const Params& params);  // validates; throws std::invalid_argument

  /// Readings of truth.step. Steps must not go backwards (stuck faults hold the last output).
  model::SensorReadings step(const AircraftPlant::Output& truth);

  /// Sensor-fault ground truth of the last step.
  const SensorFaultTruth& fault_truth() const { return truth_; }
  const Params& params() const { return params_; }
  /// Number of sensors: 13 primary + redundant.
  int sensor_count() const {
    return model::kSensorChannelCount + static_cast<int>(params_.extra.size());
  }
  /// Channel of a sensor index.
  model::SensorChannel channel_of(int sensor) const;

 private:
  double apply_fault(int fault, int sensor, double healthy, std::int64_t k);

  Params params_;
  numerics::RandomStream rng_;
  std::vector<numerics::RandomStream> extra_rng_;
  numerics::RandomStream fault_rng_;
  SensorFaultTruth truth_;
  std::array<double, model::kMaxSensors> last_output_{};
  bool has_last_ = false;
  std::array<int, model::kMaxSensors> latched_;  // index of the stuck fault holding a value, or -1
  std::array<double, model::kMaxSensors> held_{};  // its held value
};

/// Sensor index of a name: a channel name (kSensorChannelNames) or the name of a redundant
/// sensor; -1 if neither.
int sensor_index(const std::vector<ExtraSensor>& extra, std::string_view name);

}  // namespace fdisim::plant
