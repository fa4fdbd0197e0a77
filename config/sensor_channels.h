// SPDX-License-Identifier: MIT
#pragma once

// The file units of the sensor channels (model::kSensorChannelNames): a sensor fault's
// magnitudes and a redundant sensor's sigma are given in them, SI inside.

#include <string>
#include <vector>

#include "config/yaml_reader.h"
#include "model/sensor_readings.h"

namespace fdisim::config {

struct ChannelInfo {
  const char* name;
  double scale;                       ///< file value * scale = SI
  const char* unit;                   ///< of the file value
  double model::SensorNoise::*sigma;  ///< the primary sensor's noise
};

inline const ChannelInfo kChannels[] = {
    {"airspeed", 1.0, "m/s", &model::SensorNoise::airspeed_mps},
    {"alpha", kDegToRad, "deg", &model::SensorNoise::alpha_rad},
    {"beta", kDegToRad, "deg", &model::SensorNoise::beta_rad},
    {"p", kDegToRad, "deg/s", &model::SensorNoise::gyro_radps},
    {"q", kDegToRad, "deg/s", &model::SensorNoise::gyro_radps},
    {"r", kDegToRad, "deg/s", &model::SensorNoise::gyro_radps},
    {"ax", 1.0, "m/s^2", &model::SensorNoise::accel_mps2},
    {"ay", 1.0, "m/s^2", &model::SensorNoise::accel_mps2},
    {"az", 1.0, "m/s^2", &model::SensorNoise::accel_mps2},
    {"roll", kDegToRad, "deg", &model::SensorNoise::attitude_rad},
    {"pitch", kDegToRad, "deg", &model::SensorNoise::attitude_rad},
    {"yaw", kDegToRad, "deg", &model::SensorNoise::attitude_rad},
    {"altitude", 1.0, "m", &model::SensorNoise::altitude_m},
};
static_assert(sizeof(kChannels) / sizeof(kChannels[0]) == model::kSensorChannelCount);

inline std::vector<std::string> channel_names() {
  std::vector<std::string> names;
  for (const ChannelInfo& c : kChannels) names.emplace_back(c.name);
  return names;
}

/// The channel of that name; nullptr if there is none.
inline const ChannelInfo* find_channel(const std::string& channel) {
  for (const ChannelInfo& c : kChannels) {
    if (channel == c.name) return &c;
  }
  return nullptr;
}

/// The scale of a channel's file unit (1 for a name that is no channel: the reader refuses it).
inline double channel_scale(const std::string& channel) {
  const ChannelInfo* c = find_channel(channel);
  return c ? c->scale : 1.0;
}

/// What docs say of a magnitude's unit: it is its channel's.
inline constexpr const char* kChannelUnit = "channel's unit";

}  // namespace fdisim::config
