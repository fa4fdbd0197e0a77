// SPDX-License-Identifier: MIT
#include "components/record/run_scoring.h"

namespace fdisim::record {

RunScoring::RunScoring(FlightMetrics metrics, std::vector<ScoredFault> faults,
                       std::vector<Diagnoser> diagnosers, std::optional<PitchTracking> tracking)
    : metrics_(std::move(metrics)),
      diagnosers_(std::move(diagnosers)),
      tracking_(std::move(tracking)) {
  for (const Diagnoser& d : diagnosers_) scorers_.emplace_back(faults, d.targets);
}

void RunScoring::flight(std::int64_t, std::int64_t t_ns, double altitude_m, double airspeed_mps,
                        double bank_rad, double heading_rad, double pitch_rad) {
  recorded_ = true;
  metrics_.add(t_ns, altitude_m, airspeed_mps, bank_rad, heading_rad);
  if (tracking_) tracking_->add(t_ns, pitch_rad);
}

void RunScoring::verdict(const std::string& diagnoser, std::int64_t k, std::int64_t t_ns,
                         bool fault_detected, int isolated) {
  recorded_ = true;
  for (std::size_t i = 0; i < diagnosers_.size(); ++i) {
    if (diagnosers_[i].name != diagnoser) continue;
    if (k > 0) {
      for (const auto& interval : diagnosers_[i].present) {
        if (interval.first == k) scorers_[i].rejoin();
      }
    }
    scorers_[i].add(t_ns, fault_detected, isolated);
    return;
  }
}

}  // namespace fdisim::record
