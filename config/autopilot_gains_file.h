// SPDX-License-Identifier: MIT
#pragma once

// The scenario's `components.autopilot.gains` map (docs/SCENARIO.md, Autopilot gains): any
// field of control::AutopilotGains by its name, in its own unit; a key left out keeps its
// default.

#include <yaml-cpp/yaml.h>

#include "config/yaml_reader.h"
#include "control/autopilot.h"

namespace fdisim::config {

/// Reads the gains map strictly (unknown keys, non-numbers, negative values and zero command
/// limits are errors with file:line:column) over `gains`, which holds the defaults.
void read_autopilot_gains(MapReader& map, control::AutopilotGains& gains);

/// Writes every gain (the resolved set) as a YAML map that read_autopilot_gains reads back
/// exactly.
void write_autopilot_gains(YAML::Emitter& out, const control::AutopilotGains& gains);

}  // namespace fdisim::config
