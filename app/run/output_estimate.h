// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <string>

#include "config/scenario.h"

// What a run will write, estimated before it starts (issue 24: a 1e7 Hz base rate or a 1e6 s
// duration was accepted and wrote tens of GB with no warning). An upper-side estimate from the
// recorder's rows and columns, about 20 bytes a value; the run refuses above a limit unless
// told --allow-large.
namespace fdisim::run {

struct OutputEstimate {
  std::int64_t periodic_rows = 0;   ///< rows of each file the recorder writes at its divider
  std::int64_t diagnosis_rows = 0;  ///< rows over every diagnoser's file
  std::uint64_t bytes = 0;
};

OutputEstimate estimate_output(const config::Scenario& scenario);

/// 2 GiB: fifty times the longest committed scenario's run directory.
inline constexpr std::uint64_t kDefaultOutputLimitBytes = 2ull << 30;

/// Throws std::invalid_argument (bad input: nothing is written) when the estimate exceeds
/// `limit_bytes`, saying the estimate, the limit and what to change.
void refuse_large_output(const config::Scenario& scenario, bool allow_large,
                         std::uint64_t limit_bytes = kDefaultOutputLimitBytes);

/// "1.5 GB", "320 MB": for messages.
std::string human_bytes(std::uint64_t bytes);

}  // namespace fdisim::run
