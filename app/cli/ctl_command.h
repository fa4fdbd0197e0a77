// SPDX-License-Identifier: MIT
// `fdisim ctl`: add, remove or activate a diagnoser of a running launch, over DDS
// (docs/ARCHITECTURE.md, Membership changes; README "Swapping diagnosers").
#pragma once

#include <cstdint>
#include <string>

#include <CLI/CLI.hpp>

#include "dds/participant.h"
#include "dds/transport_options.h"

namespace fdisim::cli {

struct CtlOptions {
  std::string action;            ///< add, remove, activate or status
  std::string diagnoser;         ///< a diagnoser of the run's scenario (not for status)
  dds::RunChannel run;           ///< domain, token, transport as the launch printed them
  dds::TransportArgs transport;  ///< --transport, --address, --discovery-server as given
  std::uint64_t run_id = 0;      ///< 0: whatever run uses the token
  double timeout_s = 10;         ///< for the coordinator to match and answer
};

/// What the coordinator answered.
struct CtlAnswer {
  bool accepted = false;
  std::int64_t step = -1;          ///< the change takes effect at this base step
  std::int64_t granted_step = -1;  ///< the coordinator's grant when it decided
  std::string message;
};

/// Sends one command and waits for its answer. Throws std::runtime_error when no coordinator
/// matched or answered within the timeout, std::invalid_argument for a bad action.
CtlAnswer send_ctl(const CtlOptions& options);

/// Adds the `ctl` subcommand; returns it and fills `options` on parse.
CLI::App* add_ctl_command(CLI::App& app, CtlOptions& options);
/// Runs it: prints the answer; 0 accepted, 1 refused, 2 bad input, 3 no answer.
int run_ctl_command(const CtlOptions& options);

}  // namespace fdisim::cli
