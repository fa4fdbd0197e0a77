// SPDX-License-Identifier: MIT
#pragma once

#include <string>

namespace fdisim::cli {

/// `fdisim bench --modes`: steps/s of the scenario in one process, launched over shared memory
/// and over loopback UDP, next to a pipe round trip of the same payload measured in the same
/// run, the cost per hop on the critical path, and each component process's peak RSS.
int bench_modes(const std::string& scenario_path, int repeat, int window);

}  // namespace fdisim::cli
