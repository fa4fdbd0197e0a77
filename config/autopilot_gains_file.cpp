// SPDX-License-Identifier: MIT
#include "config/autopilot_gains_file.h"

#include "config/field_visitors.h"

namespace fdisim::config {

// The keys are control::AutopilotGains' table (control/autopilot.h), in its order.
void read_autopilot_gains(MapReader& map, control::AutopilotGains& gains) {
  read_fields(map, gains);
  map.finish();
}

void write_autopilot_gains(YAML::Emitter& out, const control::AutopilotGains& gains) {
  control::AutopilotGains copy = gains;
  out << YAML::BeginMap;
  FieldWriter writer(out);
  visit_fields(writer, copy);
  out << YAML::EndMap;
}

}  // namespace fdisim::config
