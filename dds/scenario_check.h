// SPDX-License-Identifier: MIT
#pragma once

#include <string>

#include "config/scenario.h"

namespace fdisim::dds {

/// The text whose FNV-1a is the run id (setup::run_id_for): the resolved scenario without its
/// live diagnoser changes. The coordinator publishes it (rt/fdisim/scenario) so that a member
/// whose own run id differs can say where (docs/PROTOCOL.md section 4.1).
std::string run_id_text(const config::Scenario& scenario);

}  // namespace fdisim::dds
