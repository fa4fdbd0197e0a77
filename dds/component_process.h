// SPDX-License-Identifier: MIT
#pragma once

#include <string>

#include "dds/participant.h"

namespace fdisim::dds {

/// How one component process joins a run.
struct ComponentOptions {
  std::string scenario_path;
  RunChannel run;
  std::string record_dir;  ///< the run directory, for a component that writes files (empty: none)
  double join_timeout_s = 30;  ///< give up when the peers or the first grant do not appear
  /// Give up when no grant came this long (the coordinator repeats its latest while it runs:
  /// it is stopped, dead, or cut off on another host): the launch's stall timeout.
  double stall_timeout_s = 5;
  int report_every = 32;  ///< steps per progress report (also sent when blocked)
  int depth = 1024;       ///< samples each data writer/reader may hold (>= window + report_every)
};

/// Exit codes of a component process.
inline constexpr int kComponentOk = 0;
inline constexpr int kComponentFailed = 1;
inline constexpr int kComponentBadInput = 2;
inline constexpr int kComponentInterrupted = 130;

/// Runs component `name` of the scenario as a member of a launched run: builds it with the
/// assembly, connects it to DDS, does the start-up handshake, steps as granted and as its
/// inputs arrive, reports digests, and leaves on END, ABORT, SIGINT or SIGTERM.
int run_component(const std::string& name, const ComponentOptions& options);

/// main() of a per-component executable and of `fdisim component NAME`: parses
/// `SCENARIO [--domain D] [--token T] [--transport X] [--record-dir DIR] [--join-timeout S]`.
int run_component_process(const std::string& name, int argc, char** argv);

}  // namespace fdisim::dds
