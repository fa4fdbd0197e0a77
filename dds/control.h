// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "fdisim_run_control.h"
#include "runtime/membership.h"

namespace fdisim::dds {

/// Host name of this machine (reports carry it: pid checks only make sense on one host).
std::string host_name();

/// Whether process `pid` on this host is alive, and if so whether it is stopped (SIGSTOP).
/// A zombie counts as dead.
struct ProcessState {
  bool alive = false;
  bool stopped = false;
};
ProcessState process_state(long long pid);

/// Membership changes on the grant (ctl::CHANGE_* <-> runtime::MembershipChange::Action).
std::vector<runtime::MembershipChange> from_msg(const std::vector<ctl::MembershipChange>& changes);
ctl::MembershipChange to_msg(const runtime::MembershipChange& change);

/// Flag set by SIGINT/SIGTERM (installed by install_stop_handlers()); polled by the loops.
bool stop_requested();
int stop_signal();
void install_stop_handlers();

}  // namespace fdisim::dds
