// SPDX-License-Identifier: MIT
#pragma once

#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "app/campaign/campaign_db.h"
#include "app/campaign/campaign_draw.h"
#include "app/campaign/campaign_file.h"
#include "app/run/simulation.h"

namespace fdisim::campaign {

struct RunnerOptions {
  int jobs = 0;         ///< worker threads; 0: std::thread::hardware_concurrency()
  int shard_index = 0;  ///< runs with index % shard_count == shard_index
  int shard_count = 1;
  /// Only the runs with index < first (0: all): the first runs of the campaign, drawn as the
  /// whole campaign draws them (the CI subset of an envelope campaign).
  int first = 0;
  /// Called on the calling thread after each run is written: (runs done now, runs to do now).
  std::function<void(int, int)> progress;
  /// Set (e.g. by a SIGINT handler) to stop: runs in flight are abandoned at their next
  /// progress point and not recorded, so that re-running resumes them.
  const std::atomic<bool>* stop = nullptr;
};

struct RunnerSummary {
  int in_shard = 0;  ///< runs of this shard
  int skipped = 0;   ///< already in the database
  int ran = 0;       ///< written now (ok or failed)
  int failed = 0;    ///< of those, failed
  bool interrupted = false;
};

/// Runs every run of the shard that the database does not hold yet, in `jobs` threads, and
/// writes each one (its rows in one transaction) as it completes. A run that throws is written
/// as failed with its message. Throws DbError (the database) and config::ConfigError.
RunnerSummary run_campaign(const Campaign& campaign, Database& db, const RunnerOptions& options);

/// The rows of one finished run (pure: used by run_campaign, exposed for tests).
struct RunRows {
  RunRow run;
  std::vector<ResultRow> results;
  std::vector<FalseAlarmRow> false_alarms;
  std::vector<StepCostRow> costs;
  std::vector<TrackingRow> tracking;
};
/// `twin`: the run flown again without the MRAC (Campaign::autopilot_twin), its tracking
/// written as controller "autopilot".
RunRows rows_of(const DrawnRun& drawn, const RunResult& result, const RunResult* twin = nullptr);

/// The tracking row of a run's pitch tracking (none when the run could not say).
std::optional<TrackingRow> tracking_row(int run, const std::string& controller,
                                        const RunResult& result);

}  // namespace fdisim::campaign
