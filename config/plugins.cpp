// SPDX-License-Identifier: MIT
#include "config/plugins.h"

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>

#include <dlfcn.h>

namespace fdisim::config {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> candidates(const std::string& name, const std::string& folder) {
  const fs::path given(name);
  if (given.is_absolute()) return {given};
  if (name.rfind("./", 0) == 0 || name.rfind("../", 0) == 0) return {fs::path(folder) / given};
  std::vector<fs::path> dirs;
  if (const char* env = std::getenv("FDISIM_PLUGIN_PATH")) {
    std::stringstream s(env);
    for (std::string dir; std::getline(s, dir, ':');) {
      if (!dir.empty()) dirs.emplace_back(dir);
    }
  }
  dirs.emplace_back(folder.empty() ? "." : folder);
  std::vector<fs::path> out;
  for (const fs::path& dir : dirs) {
    out.push_back(dir / ("lib" + name + ".so"));
    out.push_back(dir / name);
  }
  return out;
}

}  // namespace

void load_plugins(const std::vector<Value>& entries, const std::string& folder,
                  std::vector<std::string>& names) {
  static std::mutex mutex;
  static std::set<std::string> loaded;  // canonical paths: each plugin registers once
  const std::lock_guard<std::mutex> lock(mutex);
  for (const Value& entry : entries) {
    const std::string name = entry.as<std::string>();
    std::string tried;
    fs::path found;
    for (const fs::path& p : candidates(name, folder)) {
      tried += (tried.empty() ? "" : ", ") + p.string();
      std::error_code ec;
      if (fs::is_regular_file(p, ec)) {
        found = fs::canonical(p);
        break;
      }
    }
    if (found.empty()) {
      entry.fail("plugin '" + name + "' not found (looked for " + tried +
                 "; set FDISIM_PLUGIN_PATH to the folder that holds it)");
    }
    names.push_back(name);
    if (loaded.count(found.string())) continue;
    void* handle = ::dlopen(found.c_str(), RTLD_NOW | RTLD_GLOBAL);
    if (!handle) entry.fail("plugin '" + found.string() + "' cannot be loaded: " + ::dlerror());
    auto entry_point = reinterpret_cast<PluginEntry>(::dlsym(handle, kPluginEntrySymbol));
    if (!entry_point) {
      entry.fail("plugin '" + found.string() + "' has no entry point " + kPluginEntrySymbol +
                 " (define it with FDISIM_PLUGIN { ... })");
    }
    try {
      entry_point();
    } catch (const std::exception& e) {
      entry.fail("plugin '" + found.string() + "' failed to register: " + e.what());
    }
    loaded.insert(found.string());
  }
}

}  // namespace fdisim::config
