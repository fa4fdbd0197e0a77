// SPDX-License-Identifier: MIT
#pragma once

#include <string>

#include "app/run/simulation.h"
#include "config/scenario.h"

namespace fdisim::run {

/// scenario.yaml: the resolved scenario (defaults filled, aircraft inlined); with diagnosers
/// also diagnoser_params.yaml (their params with every table key, not in the run id).
void write_resolved_scenario(const std::string& dir, const config::Scenario& scenario);
/// manifest.json: versions, seed, time base, components, membership changes, fingerprint.
void write_manifest(const std::string& dir, const config::Scenario& scenario,
                    const RunResult& result);
/// The text of summary.json: steps, sim_time_s, wall_time_s, fingerprint, the flight metrics
/// and the FDI scores (README, "What a run writes").
std::string summary_json(const config::Scenario& scenario, const RunResult& result);
/// summary.json: summary_json() written into dir.
void write_summary(const std::string& dir, const config::Scenario& scenario,
                   const RunResult& result);

/// What a run that ended early says about itself (issue 24: its directory is kept, not
/// deleted): verdict `interrupted` or `failed`, the error, the failed component and step, the
/// last step every component completed. No scores: the files may end at different steps.
struct EndedEarly {
  std::string mode;  ///< run, launch
  std::string verdict;
  std::string error;
  std::string failed_component;  ///< empty: none (interrupted)
  std::int64_t last_complete_step = -1;
};
/// summary.json of such a run, written into dir.
void write_ended_early_summary(const std::string& dir, const config::Scenario& scenario,
                               const EndedEarly& ended);

/// diagnoser_changes.csv: one row per change applied (step, t_s, action, diagnoser), header
/// only when there were none. Written when the scenario has diagnosers.
void write_diagnoser_changes(const std::string& dir, const config::Scenario& scenario,
                             const std::vector<runtime::MembershipChange>& changes);
/// The manifest's `membership_changes` entries ({step, t_s, action, diagnoser}).
std::string membership_changes_json(const config::Scenario& scenario,
                                    const std::vector<runtime::MembershipChange>& changes);

}  // namespace fdisim::run
