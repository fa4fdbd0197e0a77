// SPDX-License-Identifier: MIT
// A fragment laid over a base document: the rule `base:` scenarios are meant to follow.
#pragma once

#include <yaml-cpp/yaml.h>

namespace fdisim::testing {

/// A new document: every key of `base`, with the keys `over` sets replacing base's. Maps merge
/// key by key (recursively); anything else (lists such as `faults:`, scalars) is replaced whole.
/// Neither argument is modified.
YAML::Node merged(const YAML::Node& base, const YAML::Node& over);

}  // namespace fdisim::testing
