// SPDX-License-Identifier: MIT
#include "components/config/autopilot_gains_file.h"

namespace fdisim::config {
namespace {

struct GainKey {
  const char* key;
  double control::AutopilotGains::*member;
  bool positive;  ///< > 0 (a command limit); otherwise >= 0
};

// Every field of control::AutopilotGains, in its declaration order (the order written).
const GainKey kGains[] = {
    {"tau_gyro_s", &control::AutopilotGains::tau_gyro_s, false},
    {"tau_attitude_s", &control::AutopilotGains::tau_attitude_s, false},
    {"tau_heading_s", &control::AutopilotGains::tau_heading_s, false},
    {"tau_altitude_s", &control::AutopilotGains::tau_altitude_s, false},
    {"tau_airspeed_s", &control::AutopilotGains::tau_airspeed_s, false},
    {"tau_yaw_washout_s", &control::AutopilotGains::tau_yaw_washout_s, false},
    {"k_airspeed", &control::AutopilotGains::k_airspeed, false},
    {"ki_airspeed", &control::AutopilotGains::ki_airspeed, false},
    {"i_airspeed_limit", &control::AutopilotGains::i_airspeed_limit, false},
    {"k_altitude", &control::AutopilotGains::k_altitude, false},
    {"ki_altitude", &control::AutopilotGains::ki_altitude, false},
    {"i_altitude_limit", &control::AutopilotGains::i_altitude_limit, false},
    {"pitch_cmd_limit_rad", &control::AutopilotGains::pitch_cmd_limit_rad, true},
    {"k_pitch", &control::AutopilotGains::k_pitch, false},
    {"ki_pitch", &control::AutopilotGains::ki_pitch, false},
    {"k_pitch_rate", &control::AutopilotGains::k_pitch_rate, false},
    {"i_pitch_limit", &control::AutopilotGains::i_pitch_limit, false},
    {"k_heading", &control::AutopilotGains::k_heading, false},
    {"ki_heading", &control::AutopilotGains::ki_heading, false},
    {"i_heading_limit", &control::AutopilotGains::i_heading_limit, false},
    {"bank_cmd_limit_rad", &control::AutopilotGains::bank_cmd_limit_rad, true},
    {"k_roll", &control::AutopilotGains::k_roll, false},
    {"ki_roll", &control::AutopilotGains::ki_roll, false},
    {"k_roll_rate", &control::AutopilotGains::k_roll_rate, false},
    {"i_roll_limit", &control::AutopilotGains::i_roll_limit, false},
    {"k_yaw_rate", &control::AutopilotGains::k_yaw_rate, false},
    {"ki_sideslip", &control::AutopilotGains::ki_sideslip, false},
    {"i_sideslip_limit", &control::AutopilotGains::i_sideslip_limit, false},
    {"k_lateral_accel", &control::AutopilotGains::k_lateral_accel, false},
    {"ki_lateral_accel", &control::AutopilotGains::ki_lateral_accel, false},
    {"tau_lateral_accel_s", &control::AutopilotGains::tau_lateral_accel_s, false},
};

}  // namespace

void read_autopilot_gains(MapReader& map, control::AutopilotGains& gains) {
  for (const GainKey& k : kGains) {
    gains.*k.member =
        map.optional<double>(k.key, gains.*k.member, k.positive ? positive() : non_negative());
  }
  map.finish();
}

void write_autopilot_gains(YAML::Emitter& out, const control::AutopilotGains& gains) {
  out << YAML::BeginMap;
  for (const GainKey& k : kGains) {
    out << YAML::Key << k.key << YAML::Value << format_number(gains.*k.member);
  }
  out << YAML::EndMap;
}

}  // namespace fdisim::config
