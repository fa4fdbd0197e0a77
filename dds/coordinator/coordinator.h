// SPDX-License-Identifier: MIT
#pragma once

#include <string>

#include "dds/participant.h"

namespace fdisim::coordinator {

struct Options {
  std::string scenario_path;
  dds::RunChannel run;
  std::string run_dir;  ///< writes scenario.yaml, manifest.json, summary.json here (empty: none)
  double join_timeout_s = 20;  ///< every member must be READY by then
  double stall_timeout_s = 5;  ///< a member silent this long ends the run
  int window = 256;            ///< grant lookahead [steps]; 1 = lockstep
  double speed = 0;            ///< 0: as fast as possible; F: F x real time (1 = --realtime)
  int heartbeat_fd = -1;       ///< the launch's watch (coordinator/heartbeat.h); -1: none
};

/// Exit codes (the launch returns them as its own).
inline constexpr int kOk = 0;
inline constexpr int kFailed = 1;       ///< a member crashed, stalled or failed
inline constexpr int kBadInput = 2;     ///< scenario or dataflow refused
inline constexpr int kJoinTimeout = 3;  ///< a member did not join in time
inline constexpr int kInterrupted = 130;

/// Admits the scenario's members, grants time, folds the fingerprint and ends the run.
int run(const Options& options);
/// main() of `fdisim coordinator` and `fdisim-coordinator`.
int run_process(int argc, char** argv);

}  // namespace fdisim::coordinator
