// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

// Scores one diagnoser's verdicts against the scenario's faults: the detection, isolation and
// removal delays and the false alarms of the run summary. Definitions (README, "Scoring"):
// - A fault f is active over [start_f, end_f). Its window runs from start_f to the next
//   fault's start (or the end of the run).
// - detection_delay_s: first diagnoser step t in the window with fault_detected, minus start_f.
// - isolation_delay_s: first step t in the window that isolates any target, minus start_f;
//   isolated_as: that target (isolation_correct: it is f's target).
// - removal_delay_s (faults that end, and were detected or isolated): first step t >= end_f in
//   the window with no detection and f's target not isolated, minus end_f.
// - correct_isolation_delay_s: first step t in the window that isolates f's own target, minus
//   start_f; correct_isolation_share: the share of f's active steps in its window that
//   isolate f's target.
// - longest_ambiguity_s: the longest stretch of f's active steps in its window, from the
//   diagnoser's first alarm (detection or isolation) for f on, in which f's target is not
//   isolated (another target or none): a wrong first isolation, a gap, a later drop.
// - false alarm: a step at which the diagnoser raises an alarm (detection or an isolation, where
//   there was neither at its previous step) while no fault is active and no ended fault still
//   awaits its removal.
namespace fdisim::record {

struct ScoredFault {
  int index = 0;       ///< position in the scenario's fault list
  std::string target;  ///< surface or sensor name
  std::string kind;
  std::int64_t start_ns = 0;
  std::int64_t end_ns = 0;  ///< INT64_MAX: the fault does not end
};

struct FaultScore {
  std::optional<std::int64_t> detection_delay_ns;
  std::optional<std::int64_t> isolation_delay_ns;
  std::string isolated_as;  ///< empty: not isolated
  std::optional<std::int64_t> removal_delay_ns;
  std::optional<std::int64_t> correct_isolation_delay_ns;
  std::int64_t active_steps = 0;   ///< steps of the window while f is active
  std::int64_t correct_steps = 0;  ///< of which isolate f's target
  std::int64_t longest_ambiguity_ns = 0;
  /// Share of the active steps that isolate f's target (0 without active steps).
  double correct_isolation_share() const {
    return active_steps == 0
               ? 0.0
               : static_cast<double>(correct_steps) / static_cast<double>(active_steps);
  }
};

/// Which of a diagnoser's targets the scenario's faults concern at a time (the recorder's
/// truth_target column).
class FaultTruth {
 public:
  FaultTruth(std::vector<ScoredFault> faults, std::vector<std::string> targets);
  /// The index in the target list of the fault active at t_ns (the earliest-started one),
  /// -1 when no fault is active, -2 when its target is not one this diagnoser can isolate.
  int target_at(std::int64_t t_ns) const;

 private:
  std::vector<ScoredFault> faults_;  // sorted by start
  std::vector<std::string> targets_;
};

class FdiScorer {
 public:
  FdiScorer(std::vector<ScoredFault> faults, std::vector<std::string> targets);

  /// One diagnoser step at t_ns (ascending); isolated indexes the target list, -1 none.
  void add(std::int64_t t_ns, bool fault_detected, int isolated);

  /// The diagnoser joins again after an absence (docs/ARCHITECTURE.md, Membership changes):
  /// its first alarm then counts as a new one. Its absence is not scored: only add() is.
  /// An open stretch of ambiguity ends at the absence.
  void rejoin();

  const std::vector<ScoredFault>& faults() const { return faults_; }
  const std::vector<FaultScore>& scores() const { return scores_; }
  const std::vector<std::int64_t>& false_alarm_times_ns() const { return false_alarms_; }
  const std::vector<std::string>& targets() const { return targets_; }
  /// Steps added while no fault was active and none awaited its removal (the steps at which a
  /// false alarm can be raised), and how many of them were in alarm (detection or isolation).
  std::int64_t quiet_steps() const { return quiet_steps_; }
  std::int64_t quiet_alarm_steps() const { return quiet_alarm_steps_; }

 private:
  bool in_window(std::size_t f, std::int64_t t_ns) const;

  std::vector<ScoredFault> faults_;  // sorted by start
  std::vector<std::int64_t> window_end_ns_;
  std::vector<std::string> targets_;
  std::vector<FaultScore> scores_;
  struct Ambiguity {                            // per fault, while it is active
    bool alarmed = false;                       // an alarm was raised
    std::optional<std::int64_t> open_since_ns;  // open stretch without its target isolated
  };
  std::vector<Ambiguity> ambiguity_;
  std::vector<std::int64_t> false_alarms_;
  bool previous_alarm_ = false;
  std::optional<std::int64_t>
      previous_t_ns_;  // the diagnoser's step: a stretch's last step lasts one
  std::int64_t quiet_steps_ = 0;
  std::int64_t quiet_alarm_steps_ = 0;
};

}  // namespace fdisim::record
