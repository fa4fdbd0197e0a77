// SPDX-License-Identifier: MIT
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "config/scenario.h"

// What the viewer knows of one run: its directory, read as the recorder writes it, and (when
// the viewer runs inside the process that drives the run) the progress that process reports.
// The viewer only reads: nothing here is ever waited for by the run (docs/VIEW.md).
namespace fdisim::view {

/// The progress a running `fdisim run` or `fdisim launch` reports to its viewer: plain atomics,
/// so the run's thread never takes a lock for it and never waits.
struct LiveStatus {
  std::string mode;  ///< run, launch
  std::atomic<std::int64_t> complete_step{-1};
  /// 0 running, 1 finished (ok), 2 ended early (failed or interrupted).
  std::atomic<int> state{0};
  std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();
};

/// The complete lines of `text`: everything up to and including the last '\n' (a line the
/// writer has not finished is left for later).
std::string complete_lines(const std::string& text);

/// A file name the viewer may serve: [A-Za-z0-9_.-]+ ending in .csv, .json or .yaml, no "..".
bool servable_name(const std::string& name);

/// One run directory. `path` is the final run directory; while the run is written it lives in
/// `<path>.partial-<pid>` (run::RunDirectory), which is found by itself unless given.
class RunSource {
 public:
  RunSource(std::string path, std::string staging = {},
            std::shared_ptr<const config::Scenario> scenario = nullptr,
            std::shared_ptr<LiveStatus> live = nullptr);

  /// Where the files are now: the staging folder while it exists, else the final path; empty
  /// when neither exists yet.
  std::string directory() const;
  const std::string& path() const { return path_; }

  /// The complete lines of file `name` from byte `from` on, at most `max_bytes` (cut at a line
  /// end); `next` gets the offset to ask for next time. nullopt: no such file (yet).
  std::optional<std::string> read(const std::string& name, std::uint64_t from,
                                  std::uint64_t max_bytes, std::uint64_t* next) const;

  /// JSON: scenario name, time base, references, surfaces, diagnosers (targets, signals, the
  /// kind's plots), faults, membership, the files and their sizes, summary.json when there.
  std::string meta_json() const;
  /// JSON: state, last recorded / complete step, simulated and wall time, real-time factor
  /// (over the last seconds and overall), members present and the active diagnoser.
  std::string status_json();

 private:
  std::shared_ptr<const config::Scenario> scenario() const;
  std::int64_t last_recorded_step(const std::string& dir) const;

  std::string path_;
  std::string staging_;
  std::shared_ptr<LiveStatus> live_;
  mutable std::mutex mutex_;  // guards the lazily loaded scenario and the rate samples
  mutable std::shared_ptr<const config::Scenario> scenario_;
  mutable bool scenario_tried_ = false;
  struct Sample {
    double wall_s;
    std::int64_t step;
  };
  std::vector<Sample> samples_;
  std::chrono::steady_clock::time_point created_ = std::chrono::steady_clock::now();
};

}  // namespace fdisim::view
