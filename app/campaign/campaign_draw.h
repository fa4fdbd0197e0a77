// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "app/campaign/campaign_file.h"
#include "config/scenario.h"

namespace fdisim::campaign {

/// One run of a campaign, fully resolved.
struct DrawnRun {
  int index = 0;
  std::uint64_t draw_seed = 0;  ///< derive_seed(campaign seed, "run-<index>")
  /// The drawn class's name; with faults_per_run the windows' distinct classes in name order
  /// joined by '+' (e.g. aileron-stuck+fault-free).
  std::string fault_class;
  double magnitude = 0.0;  ///< drawn magnitude in the class's file units (0: none)
  /// Per fault of the scenario (its order): the class and the signed magnitude drawn.
  std::vector<std::string> fault_classes;
  std::vector<double> magnitudes;
  std::string scenario_yaml;  ///< config::to_yaml of the scenario: `fdisim run` replays it
  config::Scenario scenario;
};

/// Draws run `index` from numerics::RandomStream(derive_seed(campaign.seed, "run-<index>")) in a
/// fixed order (class, target, magnitude, sign, start, duration, wind, model error, seed), so
/// run i is the same whatever the worker, the order or the parallelism. The envelope
/// dispersions draw from streams of their own, derive_seed(that seed, "envelope") and
/// derive_seed(that seed, "model-error/<diagnoser>"), so that a campaign without them draws
/// exactly what it drew before they existed (docs/CAMPAIGNS.md). The scenario goes
/// through the project's scenario reader (load_scenario_text); its relative paths resolve
/// against the base scenario's folder. Throws config::ConfigError if the drawn scenario is
/// refused.
DrawnRun draw_run(const Campaign& campaign, int index);

/// A scenario with one fault class's fault at a given magnitude, start and duration (used by
/// draw_run and by load_campaign's checks). `target` is one of the class's targets.
std::string fault_yaml(const FaultClass& c, const std::string& target, double magnitude,
                       bool negative, double start_s, double duration_s);

}  // namespace fdisim::campaign
