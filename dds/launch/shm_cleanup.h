// SPDX-License-Identifier: MIT
#pragma once

#include <ctime>
#include <set>
#include <string>

namespace fdisim::launch {

/// Fast DDS files in /dev/shm (fastrtps_*, sem.fastrtps_*, fast_datasharing_*).
std::set<std::string> fastdds_shm_files();
/// Paths under /dev/shm that a live process maps or holds open.
std::set<std::string> shm_files_in_use();
/// Whether `name` (a file name in /dev/shm) is a Fast DDS shared-memory port of `domain`:
/// fastrtps_port<N>, fastrtps_port<N>_el or sem.fastrtps_port<N>_mutex with N in the domain's
/// port range 7400 + 250 domain + [0, 250).
bool is_port_file_of_domain(const std::string& name, int domain);
/// Removes Fast DDS files in /dev/shm that no live process maps or holds open (the leftovers
/// of SIGKILLed participants): those modified at or after `since`, and, when `domain` >= 0,
/// every port file of that domain whatever its age. Returns how many were removed.
int remove_stale_shm(std::time_t since, int domain = -1);
/// Removes the port files of `domain` that no live process uses. A port left by a SIGKILLed
/// participant keeps its old state, and a new participant that opens it (same domain, same
/// participant id) never hears anyone: every later run in the domain fails to join. Returns
/// how many were removed.
int remove_stale_domain_ports(int domain);

}  // namespace fdisim::launch
