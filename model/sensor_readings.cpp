// SPDX-License-Identifier: MIT
#include "model/sensor_readings.h"

namespace fdisim::model {

double channel_value(const SensorReadings& r, SensorChannel channel) {
  switch (channel) {
    case SensorChannel::airspeed:
      return r.airspeed_mps;
    case SensorChannel::alpha:
      return r.alpha_rad;
    case SensorChannel::beta:
      return r.beta_rad;
    case SensorChannel::p:
      return r.gyro_B_radps.x();
    case SensorChannel::q:
      return r.gyro_B_radps.y();
    case SensorChannel::r:
      return r.gyro_B_radps.z();
    case SensorChannel::ax:
      return r.accel_B_mps2.x();
    case SensorChannel::ay:
      return r.accel_B_mps2.y();
    case SensorChannel::az:
      return r.accel_B_mps2.z();
    case SensorChannel::roll:
      return r.euler_rad.x();
    case SensorChannel::pitch:
      return r.euler_rad.y();
    case SensorChannel::yaw:
      return r.euler_rad.z();
    case SensorChannel::altitude:
      return r.altitude_m;
  }
  return 0.0;
}

void set_channel_value(SensorReadings& r, SensorChannel channel, double value) {
  switch (channel) {
    case SensorChannel::airspeed:
      r.airspeed_mps = value;
      return;
    case SensorChannel::alpha:
      r.alpha_rad = value;
      return;
    case SensorChannel::beta:
      r.beta_rad = value;
      return;
    case SensorChannel::p:
      r.gyro_B_radps.x() = value;
      return;
    case SensorChannel::q:
      r.gyro_B_radps.y() = value;
      return;
    case SensorChannel::r:
      r.gyro_B_radps.z() = value;
      return;
    case SensorChannel::ax:
      r.accel_B_mps2.x() = value;
      return;
    case SensorChannel::ay:
      r.accel_B_mps2.y() = value;
      return;
    case SensorChannel::az:
      r.accel_B_mps2.z() = value;
      return;
    case SensorChannel::roll:
      r.euler_rad.x() = value;
      return;
    case SensorChannel::pitch:
      r.euler_rad.y() = value;
      return;
    case SensorChannel::yaw:
      r.euler_rad.z() = value;
      return;
    case SensorChannel::altitude:
      r.altitude_m = value;
      return;
  }
}

}  // namespace fdisim::model
