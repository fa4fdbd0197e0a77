// SPDX-License-Identifier: MIT
#pragma once

#include <string>

namespace fdisim::config {

/// The first key at which two resolved scenarios (YAML text) differ, in `ours`'s order, as
/// "components.sensors.noise (here true, the run's false)"; a key only one side has says
/// "(here absent, ...)" or "(..., the run's absent)". Empty when both hold the same values.
/// Text that is not YAML gives "the run's scenario (not YAML)".
std::string first_difference(const std::string& ours, const std::string& theirs);

}  // namespace fdisim::config
