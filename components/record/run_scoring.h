// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "components/record/fdi_scoring.h"
#include "components/record/flight_metrics.h"
#include "components/record/pitch_tracking.h"
#include "components/record/record_sink.h"

namespace fdisim::record {

/// The scoring of a run, a step of its own over what the recorder recorded: the flight
/// metrics over the aircraft_state rows and, per diagnoser, its FDI scores over its verdict
/// rows (fdi_scoring.h), and the pitch tracking when it is given one (pitch_tracking.h). Rows
/// of a diagnoser it was not given (mrac's signals) are ignored.
class RunScoring final : public RecordSink {
 public:
  struct Diagnoser {
    std::string name;
    std::vector<std::string> targets;  ///< Diagnoser::target_names()
    /// Base-step intervals [from, to) it was present (runtime::Membership::intervals): where
    /// one begins after step 0 it joins again, and its first alarm counts as a new one.
    std::vector<std::pair<std::int64_t, std::int64_t>> present;
  };

  /// `metrics`: reference and transient set, no samples yet.
  RunScoring(FlightMetrics metrics, std::vector<ScoredFault> faults,
             std::vector<Diagnoser> diagnosers,
             std::optional<PitchTracking> tracking = std::nullopt);

  void flight(std::int64_t k, std::int64_t t_ns, double altitude_m, double airspeed_mps,
              double bank_rad, double heading_rad, double pitch_rad) override;
  void verdict(const std::string& diagnoser, std::int64_t k, std::int64_t t_ns, bool fault_detected,
               int isolated) override;

  /// Whether anything was recorded (a run without a recorder has no scores).
  bool recorded() const { return recorded_; }
  const FlightMetrics& metrics() const { return metrics_; }
  /// One scorer per diagnoser, in the order given.
  const std::vector<FdiScorer>& scorers() const { return scorers_; }
  /// The pitch tracking, when the run can say (run::make_scoring).
  const std::optional<PitchTracking>& tracking() const { return tracking_; }

 private:
  FlightMetrics metrics_;
  std::vector<Diagnoser> diagnosers_;
  std::vector<FdiScorer> scorers_;
  std::optional<PitchTracking> tracking_;
  bool recorded_ = false;
};

}  // namespace fdisim::record
