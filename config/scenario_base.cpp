// SPDX-License-Identifier: MIT
#include "config/scenario_base.h"

#include <algorithm>
#include <filesystem>
#include <optional>
#include <vector>

namespace fdisim::config {
namespace {

namespace fs = std::filesystem;

// The files of the chain, as canonical paths, for loop detection whatever the spelling.
std::string identity(const std::string& path) {
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(fs::path(path), ec);
  return ec ? fs::path(path).lexically_normal().string() : canonical.string();
}

std::string chain_text(const std::vector<std::string>& files, const std::string& closing) {
  std::string text;
  for (const std::string& f : files) text += f + " -> ";
  return text + closing;
}

Value on_bases(const YAML::Node& node, const std::string& path, std::vector<std::string>& chain,
               std::vector<std::string>& chain_names) {
  const Value root(node, node.Mark(), path, "");
  if (!node.IsMap()) return root;  // the caller's as_map() says what is wrong
  MapReader keys(root);
  const std::optional<Value> base = keys.find("base");
  if (!base) return root;

  const std::string name = base->as<std::string>();
  if (name.empty()) base->fail("expected the path of a scenario file, found an empty string");
  const std::string base_path = (fs::path(path).parent_path() / name).lexically_normal().string();
  const std::string id = identity(base_path);
  if (std::find(chain.begin(), chain.end(), id) != chain.end()) {
    base->fail("base '" + name + "' closes a loop of bases: " + chain_text(chain_names, base_path));
  }
  YAML::Node base_node;
  try {
    base_node = read_yaml_file(base_path);
  } catch (const ConfigError& e) {
    base->fail("cannot use base file '" + base_path +
               "' (named relative to this file's folder): " + e.what());
  }
  if (!base_node.IsMap()) {
    base->fail("expected base file '" + base_path + "' to hold a map of scenario keys");
  }
  chain.push_back(id);
  chain_names.push_back(base_path);
  const Value below = on_bases(base_node, base_path, chain, chain_names);
  return root.on_base(below);
}

}  // namespace

Value scenario_root_on_bases(const YAML::Node& root, const std::string& path) {
  std::vector<std::string> chain = {identity(path)};
  std::vector<std::string> names = {path};
  return on_bases(root, path, chain, names);
}

}  // namespace fdisim::config
