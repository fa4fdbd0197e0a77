// SPDX-License-Identifier: MIT
#include "components/record/fdi_scoring.h"

#include <algorithm>
#include <limits>

namespace fdisim::record {
namespace {

std::vector<ScoredFault> by_start(std::vector<ScoredFault> faults) {
  std::stable_sort(faults.begin(), faults.end(), [](const ScoredFault& a, const ScoredFault& b) {
    return a.start_ns < b.start_ns;
  });
  return faults;
}

}  // namespace

FaultTruth::FaultTruth(std::vector<ScoredFault> faults, std::vector<std::string> targets)
    : faults_(by_start(std::move(faults))), targets_(std::move(targets)) {}

int FaultTruth::target_at(std::int64_t t_ns) const {
  for (const ScoredFault& f : faults_) {
    if (t_ns < f.start_ns || t_ns >= f.end_ns) continue;
    const auto it = std::find(targets_.begin(), targets_.end(), f.target);
    return it == targets_.end() ? -2 : static_cast<int>(it - targets_.begin());
  }
  return -1;
}

FdiScorer::FdiScorer(std::vector<ScoredFault> faults, std::vector<std::string> targets)
    : faults_(by_start(std::move(faults))), targets_(std::move(targets)) {
  for (std::size_t f = 0; f < faults_.size(); ++f) {
    std::int64_t end = std::numeric_limits<std::int64_t>::max();
    for (std::size_t g = f + 1; g < faults_.size(); ++g) {
      if (faults_[g].start_ns > faults_[f].start_ns) {
        end = faults_[g].start_ns;
        break;
      }
    }
    window_end_ns_.push_back(end);
  }
  scores_.resize(faults_.size());
  ambiguity_.resize(faults_.size());
}

bool FdiScorer::in_window(std::size_t f, std::int64_t t_ns) const {
  return t_ns >= faults_[f].start_ns && t_ns < window_end_ns_[f];
}

void FdiScorer::rejoin() {
  previous_alarm_ = false;
  previous_t_ns_.reset();
  for (Ambiguity& a : ambiguity_) a.open_since_ns.reset();
}

void FdiScorer::add(std::int64_t t_ns, bool fault_detected, int isolated) {
  const bool isolating = isolated >= 0 && isolated < static_cast<int>(targets_.size());
  bool quiet = true;
  for (std::size_t f = 0; f < faults_.size(); ++f) {
    const ScoredFault& fault = faults_[f];
    FaultScore& score = scores_[f];
    const bool active = t_ns >= fault.start_ns && t_ns < fault.end_ns;
    if (active) quiet = false;
    if (!in_window(f, t_ns)) continue;
    if (fault_detected && !score.detection_delay_ns)
      score.detection_delay_ns = t_ns - fault.start_ns;
    if (isolating && !score.isolation_delay_ns) {
      score.isolation_delay_ns = t_ns - fault.start_ns;
      score.isolated_as = targets_[static_cast<std::size_t>(isolated)];
    }
    const bool correct = isolating && targets_[static_cast<std::size_t>(isolated)] == fault.target;
    if (correct && !score.correct_isolation_delay_ns)
      score.correct_isolation_delay_ns = t_ns - fault.start_ns;
    if (active) {
      ++score.active_steps;
      if (correct) ++score.correct_steps;
      Ambiguity& a = ambiguity_[f];
      if (fault_detected || isolating) a.alarmed = true;
      if (correct) {
        a.open_since_ns.reset();
      } else if (a.alarmed) {
        if (!a.open_since_ns) a.open_since_ns = t_ns;
        // The stretch so far, counting this step's own duration (the last step interval).
        const std::int64_t step_ns = previous_t_ns_ ? t_ns - *previous_t_ns_ : 0;
        score.longest_ambiguity_ns =
            std::max(score.longest_ambiguity_ns, t_ns - *a.open_since_ns + step_ns);
      }
    }
    const bool noticed = score.detection_delay_ns || score.isolation_delay_ns;
    if (t_ns >= fault.end_ns && noticed && !score.removal_delay_ns) {
      const bool still_isolated =
          isolating && targets_[static_cast<std::size_t>(isolated)] == fault.target;
      if (!fault_detected && !still_isolated) {
        score.removal_delay_ns = t_ns - fault.end_ns;
      } else {
        quiet = false;  // awaiting removal: an alarm now is the old fault's, not a false one
      }
    }
  }
  const bool alarm = fault_detected || isolating;
  if (alarm && !previous_alarm_ && quiet) false_alarms_.push_back(t_ns);
  if (quiet) {
    ++quiet_steps_;
    if (alarm) ++quiet_alarm_steps_;
  }
  previous_alarm_ = alarm;
  previous_t_ns_ = t_ns;
}

}  // namespace fdisim::record
