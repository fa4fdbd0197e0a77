// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "components/record/fdi_scoring.h"
#include "components/record/flight_metrics.h"
#include "components/record/pitch_tracking.h"
#include "config/scenario.h"
#include "model/trim.h"
#include "runtime/membership.h"

namespace fdisim {

/// How to run a scenario in one process.
struct RunOptions {
  std::string
      record_dir;  ///< the run directory for the components that write files; empty: no files
  /// false: leave out the components that publish nothing (the recorder), and so the scores
  /// (benchmarks of the flight itself).
  bool with_sinks = true;
  /// Called now and then with (steps done, steps in all), from the stepping thread.
  std::function<void(std::int64_t, std::int64_t)> progress;
  /// Asked as often as `progress` is called; true ends the run there (RunInterrupted).
  std::function<bool()> stop_requested;
};

/// The run ended early: interrupted (RunOptions::stop_requested), or a component failed
/// (`component` non-empty; what() is its message). Every component has flushed its files up
/// to the end of `last_complete_step`.
class RunEndedEarly : public std::runtime_error {
 public:
  RunEndedEarly(const std::string& what, std::string component, std::int64_t last_complete_step)
      : std::runtime_error(what),
        component_(std::move(component)),
        last_complete_step_(last_complete_step) {}
  bool interrupted() const { return component_.empty(); }
  const std::string& component() const { return component_; }
  std::int64_t last_complete_step() const { return last_complete_step_; }

 private:
  std::string component_;
  std::int64_t last_complete_step_;
};

/// What a run gives back.
struct RunResult {
  std::int64_t steps = 0;  ///< base steps advanced: steps 0..steps were computed
  std::int64_t dt_ns = 0;
  std::uint64_t run_id = 0;
  std::uint64_t fingerprint = 0;
  double wall_time_s = 0.0;
  std::vector<std::string> schedule;  ///< component names in run order
  model::TrimPoint trim;
  bool has_metrics = false;
  record::FlightMetrics metrics;
  /// The pitch tracking (run::pitch_tracking_for), when recorded and the run can say.
  std::optional<record::PitchTracking> tracking;
  /// FDI scores per diagnoser (scenario order), when anything was recorded.
  struct DiagnoserScores {
    std::string name;
    std::string kind;
    record::FdiScorer scorer;
    /// Base-step intervals [from, to) it was present (to = INT64_MAX: to the end); it is
    /// scored only over them.
    std::vector<std::pair<std::int64_t, std::int64_t>> present;
  };
  /// Every diagnoser change applied (scheduled and live), in order.
  std::vector<runtime::MembershipChange> diagnoser_changes;
  std::vector<DiagnoserScores> diagnosers;
  /// Per diagnoser (scenario order): wall time in its step() [ns] and its steps. Timing only.
  struct DiagnoserCost {
    std::string name;
    std::int64_t step_wall_ns = 0;
    std::int64_t steps = 0;
  };
  std::vector<DiagnoserCost> diagnoser_costs;
};

/// Builds the scenario's components, wires them over the in-process bus and runs every step
/// 0..scenario.steps(). Throws runtime::WiringError, config::ConfigError (bad input, before
/// step 0), RunEndedEarly.
RunResult run_in_process(const config::Scenario& scenario, const RunOptions& options);

}  // namespace fdisim
