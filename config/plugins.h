// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

#include "config/yaml_reader.h"

// Plugins: shared libraries that register diagnoser kinds (docs/EXTENDING.md). A scenario names
// them in `plugins:`; every process that loads the scenario loads them, so a user's scheme runs
// in `fdisim run` and in every process of `fdisim launch` with no change to fdisim itself.
//
// A plugin defines, once:
//   FDISIM_PLUGIN { fdisim::config::register_diagnoser_kind({...}); }
namespace fdisim::config {

/// The entry point a plugin defines (FDISIM_PLUGIN); called once per process and plugin.
using PluginEntry = void (*)();
inline constexpr const char* kPluginEntrySymbol = "fdisim_plugin_register";

/// Where a plugin name is looked for: an absolute or `./`-relative path as given (relative to
/// the scenario's folder); otherwise `lib<name>.so` and `<name>` in each folder of the
/// FDISIM_PLUGIN_PATH environment variable (colon-separated), then the scenario's folder.
/// Loads each plugin once per process. Throws ConfigError at the entry (not found, not loadable,
/// no entry point, or its registration failed).
void load_plugins(const std::vector<Value>& entries, const std::string& scenario_folder,
                  std::vector<std::string>& names);

}  // namespace fdisim::config

#define FDISIM_PLUGIN extern "C" void fdisim_plugin_register()
