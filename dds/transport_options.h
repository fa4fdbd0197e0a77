// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "dds/participant.h"

namespace fdisim::dds {

/// The transport options every process of a run takes (launch, coordinator, component, ctl):
/// --transport, --address, --discovery-server. --address and --discovery-server default to the
/// variables FDISIM_ADDRESS and FDISIM_DISCOVERY_SERVER, so one shell profile per lab host
/// sets them once (docs/DEPLOYMENT.md).
struct TransportArgs {
  std::string transport = "localhost";
  std::string address;
  std::string discovery_server;
};

void add_transport_options(CLI::App& app, TransportArgs& args);

/// Fills run.transport, .address, .discovery_server; throws std::invalid_argument naming the
/// option for a bad value (an address that is not dotted IPv4, lab without an address).
void apply_transport_options(const TransportArgs& args, RunChannel& run);

/// The same options again, for a child process of the launch.
std::vector<std::string> transport_arguments(const RunChannel& run);

}  // namespace fdisim::dds
