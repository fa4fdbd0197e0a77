// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace fdisim::testing {

nlohmann::json read_json(const std::string& path);

/// One `fdisim launch` of examples/external_diagnoser/scenario.yaml (20 s at 200 Hz, diagnoser
/// "ext" at divider 4) under `dir`, with `external` (a command; the run's domain, token, last step
/// and divider appended) started once the launch has printed its line; returns the summary.
nlohmann::json launched_external_run(const std::string& dir, const std::string& token, int domain,
                                     std::vector<std::string> external);

}  // namespace fdisim::testing
