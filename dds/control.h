// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "fdisim_run_control.h"
#include "runtime/membership.h"

namespace fdisim::dds {

/// Host name of this machine (reports carry it, for messages only).
std::string host_name();

/// Where this process's pid means something: "<kernel boot id>/<pid namespace inode>". Two
/// processes with the same id can check each other's pids (/proc); the host name is not enough
/// (two machines may share it, and a process in another pid namespace has other pids). Empty
/// when /proc does not tell.
std::string host_id();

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
