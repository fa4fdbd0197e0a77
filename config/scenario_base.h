// SPDX-License-Identifier: MIT
#pragma once

#include <string>

#include <yaml-cpp/yaml.h>

#include "config/yaml_reader.h"

namespace fdisim::config {

/// The root map of a scenario file on its `base:` chain (docs/SCENARIO.md, "A scenario on a
/// base"). `base: FILE` (FILE relative to the folder of the file that names it) gives every
/// key of FILE that this file does not set; a key both set to a map merges key by key,
/// recursively; any other value (a list such as faults: or diagnosers:, a scalar) replaces
/// the base's whole. FILE may have a base of its own. Every value keeps the file and line
/// that wrote it, so later errors and relative paths refer to that file.
///
/// Throws ConfigError at the `base:` key when its file cannot be read, is not a map, or closes
/// a loop of bases. The `base` key itself is left in the map for the caller to accept.
Value scenario_root_on_bases(const YAML::Node& root, const std::string& path);

}  // namespace fdisim::config
