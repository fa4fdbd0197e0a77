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
/// Removes Fast DDS files in /dev/shm modified at or after `since` that no live process maps
/// or holds open (the leftovers of SIGKILLed participants). Returns how many were removed.
int remove_stale_shm(std::time_t since);

}  // namespace fdisim::launch
