// SPDX-License-Identifier: MIT
#include "config/scenario_diff.h"

#include <algorithm>

#include <yaml-cpp/yaml.h>

namespace fdisim::config {

namespace {
/// A value as one short line, for the message.
std::string shown(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "absent";
  if (node.IsScalar()) return node.Scalar().substr(0, 40);
  YAML::Emitter out;
  out << YAML::Flow << node;
  std::string text = out.c_str();
  return text.size() > 40 ? text.substr(0, 37) + "..." : text;
}

std::string join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

// Const nodes throughout: yaml-cpp's non-const operator[] would add the key it looks up, and a
// key that is missing gives an undefined node, which only IsDefined() may be asked about.
std::string differ(const std::string& path, const YAML::Node& a, const YAML::Node& b) {
  const std::string where = path.empty() ? "the scenario" : path;
  if (!a.IsDefined() || !b.IsDefined() || a.Type() != b.Type()) {
    return where + " (here " + shown(a) + ", the run's " + shown(b) + ")";
  }
  if (a.IsMap()) {
    for (const auto& item : a) {
      const std::string key = item.first.as<std::string>();
      const std::string d = differ(join(path, key), item.second, b[key]);
      if (!d.empty()) return d;
    }
    for (const auto& item : b) {
      const std::string key = item.first.as<std::string>();
      if (!a[key].IsDefined()) {
        return join(path, key) + " (here absent, the run's " + shown(item.second) + ")";
      }
    }
    return "";
  }
  if (a.IsSequence()) {
    const std::size_t n = std::max(a.size(), b.size());
    for (std::size_t i = 0; i < n; ++i) {
      const std::string d = differ(path + "[" + std::to_string(i) + "]", a[i], b[i]);
      if (!d.empty()) return d;
    }
    return "";
  }
  if (a.IsScalar() && a.Scalar() != b.Scalar()) {
    return where + " (here " + shown(a) + ", the run's " + shown(b) + ")";
  }
  return "";
}

}  // namespace

std::string first_difference(const std::string& ours, const std::string& theirs) {
  YAML::Node a, b;
  try {
    a = YAML::Load(ours);
    b = YAML::Load(theirs);
  } catch (const YAML::Exception&) {
    return "the run's scenario (not YAML)";
  }
  return differ("", a, b);
}

}  // namespace fdisim::config
