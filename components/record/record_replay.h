// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "components/record/record_sink.h"

namespace fdisim::record {

/// Feeds `sink` the rows a recorder wrote into `dir` (record_sink.h): every row of
/// aircraft_state.csv, then every row of diagnosis_<name>.csv for each of `diagnosers`, with
/// t_ns = step * dt_ns. The files hold every number exactly (csv_writer.h), so the sink sees
/// what the recorder handed over as it wrote them. Returns false, feeding nothing, when `dir`
/// has no aircraft_state.csv (nothing was recorded). Throws std::runtime_error for a file
/// that cannot be read or lacks a column.
bool replay_recorded_files(const std::string& dir, std::int64_t dt_ns,
                           const std::vector<std::string>& diagnosers, RecordSink& sink);

}  // namespace fdisim::record
