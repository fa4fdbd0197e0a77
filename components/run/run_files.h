// SPDX-License-Identifier: MIT
#pragma once

#include <string>

#include "components/config/scenario.h"
#include "components/simulation.h"

namespace fdisim::run {

/// scenario.yaml: the resolved scenario (defaults filled, aircraft inlined).
void write_resolved_scenario(const std::string& dir, const config::Scenario& scenario);
/// manifest.json: versions, seed, time base, components, membership changes, fingerprint.
void write_manifest(const std::string& dir, const config::Scenario& scenario,
                    const RunResult& result);
/// summary.json: steps, sim_time_s, wall_time_s, fingerprint, and the flight metrics.
void write_summary(const std::string& dir, const config::Scenario& scenario,
                   const RunResult& result);

}  // namespace fdisim::run
