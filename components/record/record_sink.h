// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <string>

namespace fdisim::record {

/// The files of a run directory that a recorder writes and the scoring reads back.
inline constexpr const char* kAircraftStateFile = "aircraft_state.csv";
inline std::string diagnosis_file(const std::string& diagnoser) {
  return "diagnosis_" + diagnoser + ".csv";
}

/// Takes what a recorder records, row by row in step order: the rows of aircraft_state.csv
/// and of each diagnosis_<name>.csv. The recorder hands them over as it writes them (in one
/// process), or they are read back from its files afterwards (record_replay.h): whoever
/// consumes them (run_scoring.h) sees the same rows either way.
class RecordSink {
 public:
  virtual ~RecordSink() = default;
  /// The true flight at base step k (t_ns = k * dt).
  virtual void flight(std::int64_t k, std::int64_t t_ns, double altitude_m, double airspeed_mps,
                      double bank_rad, double heading_rad, double pitch_rad) = 0;
  /// A diagnoser's verdict of its own step k; isolated indexes its targets, -1 none.
  virtual void verdict(const std::string& diagnoser, std::int64_t k, std::int64_t t_ns,
                       bool fault_detected, int isolated) = 0;
};

}  // namespace fdisim::record
