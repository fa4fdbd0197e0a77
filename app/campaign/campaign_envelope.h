// SPDX-License-Identifier: MIT
#pragma once

#include "app/campaign/campaign_file.h"
#include "config/yaml_reader.h"

// Reading the envelope dispersions of a campaign file (docs/CAMPAIGNS.md, Envelope
// dispersions) and checking them against the base at the ends of their ranges.
namespace fdisim::campaign {

/// A number (fixed) or [min, max] with min <= max, each within bounds.
Range read_range(const config::Value& v, const config::Bounds& bounds = config::Bounds{});

/// Reads `trim`, `duration_s`, `faults_per_run` and `diagnoser_model_error` of the dispersions
/// into c.envelope (c.base must be loaded). Every corner of the trim ranges must trim, for the
/// truth aircraft and for each diagnoser's own model (at both ends of its model error), so
/// that a campaign that cannot fly fails at load time, at the key. Throws config::ConfigError.
void read_envelope(config::MapReader& dispersions, Campaign& c);

/// The shortest run the campaign draws [s] (the base's length without a duration dispersion).
double shortest_run_s(const Campaign& c);

/// The longest time a fault class's fault may take from its start window's origin to its end
/// [s]: the shortest run, or with faults_per_run the shortest run cut into the most windows.
double fault_room_s(const Campaign& c);

}  // namespace fdisim::campaign
