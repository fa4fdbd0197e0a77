// SPDX-License-Identifier: MIT
#include "config/autopilot_gains_file.h"

namespace fdisim::config {

// The keys are control::autopilot_gain_fields(), in its order (the order written).
void read_autopilot_gains(MapReader& map, control::AutopilotGains& gains) {
  for (const control::AutopilotGainField& f : control::autopilot_gain_fields()) {
    gains.*f.member =
        map.optional<double>(f.name, gains.*f.member, f.positive ? positive() : non_negative());
  }
  map.finish();
}

void write_autopilot_gains(YAML::Emitter& out, const control::AutopilotGains& gains) {
  out << YAML::BeginMap;
  for (const control::AutopilotGainField& f : control::autopilot_gain_fields()) {
    out << YAML::Key << f.name << YAML::Value << format_number(gains.*f.member);
  }
  out << YAML::EndMap;
}

}  // namespace fdisim::config
