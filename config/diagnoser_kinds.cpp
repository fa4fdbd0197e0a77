// SPDX-License-Identifier: MIT
#include "config/diagnoser_kinds.h"

#include <algorithm>
#include <deque>
#include <mutex>
#include <stdexcept>

#include "model/aircraft_model.h"
#include "model/trim.h"

namespace fdisim::config {
namespace {

// A deque: find_diagnoser_kind() hands out pointers, which must survive a later registration
// (a plugin loaded by another scenario, possibly on another thread of a campaign). The mutex
// makes registration and look-up safe from several threads; entries are never removed.
std::deque<DiagnoserKind>& registry() {
  static std::deque<DiagnoserKind> kinds = [] {
    std::vector<DiagnoserKind> builtin;
    detail::add_builtin_diagnoser_kinds(builtin);
    return std::deque<DiagnoserKind>(std::make_move_iterator(builtin.begin()),
                                     std::make_move_iterator(builtin.end()));
  }();
  return kinds;
}

std::mutex& registry_mutex() {
  static std::mutex mutex;
  return mutex;
}

const DiagnoserKind* find_locked(const std::string& kind) {
  for (const DiagnoserKind& k : registry()) {
    if (k.kind == kind) return &k;
  }
  return nullptr;
}

bool plain_name(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-';
  });
}

}  // namespace

void register_diagnoser_kind(DiagnoserKind kind) {
  if (!plain_name(kind.kind)) {
    throw std::invalid_argument("diagnoser kind '" + kind.kind +
                                "': expected letters, digits, '_' or '-'");
  }
  if (!kind.make) throw std::invalid_argument("diagnoser kind '" + kind.kind + "': no make");
  const std::lock_guard<std::mutex> lock(registry_mutex());
  if (find_locked(kind.kind)) {
    throw std::invalid_argument("diagnoser kind '" + kind.kind + "' is already registered");
  }
  registry().push_back(std::move(kind));
}

const DiagnoserKind* find_diagnoser_kind(const std::string& kind) {
  const std::lock_guard<std::mutex> lock(registry_mutex());
  return find_locked(kind);
}

std::vector<std::string> diagnoser_kind_names() {
  const std::lock_guard<std::mutex> lock(registry_mutex());
  std::vector<std::string> names;
  for (const DiagnoserKind& k : registry()) names.push_back(k.kind);
  std::sort(names.begin(), names.end());
  return names;
}

namespace {

const DiagnoserKind& kind_of(const DiagnoserSpec& spec) {
  const DiagnoserKind* kind = find_diagnoser_kind(spec.kind);
  if (!kind)
    throw std::invalid_argument("diagnoser '" + spec.name + "': unknown kind '" + spec.kind + "'");
  return *kind;
}

MapReader params_of(const Scenario& scenario, const DiagnoserSpec& spec, YAML::Node& node) {
  node = YAML::Load(spec.params_yaml);
  const std::string& file = spec.source_file.empty() ? scenario.source_path : spec.source_file;
  return Value(node, node.Mark(), file, "diagnosers." + spec.name + ".params").as_map();
}

// The trim the diagnoser is built at: the truth's, or its own aircraft's at the same request.
model::TrimPoint trim_of(const Scenario& scenario, const DiagnoserSpec& spec,
                         const model::TrimPoint& truth) {
  if (!spec.has_aircraft) return truth;
  try {
    return model::trim_straight_and_level(model::AircraftModel(spec.aircraft), scenario.trim);
  } catch (const std::exception& e) {
    throw std::invalid_argument(
        "diagnoser '" + spec.name +
        "': its aircraft does not trim at the scenario's flight point: " + e.what());
  }
}

}  // namespace

std::unique_ptr<diagnosis::Diagnoser> make_diagnoser(const Scenario& scenario,
                                                     const DiagnoserSpec& spec,
                                                     const model::TrimPoint& trim) {
  const DiagnoserKind& kind = kind_of(spec);
  YAML::Node node;
  MapReader params = params_of(scenario, spec, node);
  const model::TrimPoint own_trim = trim_of(scenario, spec, trim);
  std::unique_ptr<diagnosis::Diagnoser> d =
      kind.make(params, DiagnoserContext{scenario, spec, &own_trim});
  if (!d) throw std::logic_error("diagnoser kind '" + spec.kind + "' built nothing");
  return d;
}

diagnosis::DiagnoserNames diagnoser_names(const Scenario& scenario, const DiagnoserSpec& spec,
                                          const model::TrimPoint& trim) {
  const DiagnoserKind& kind = kind_of(spec);
  if (!kind.names) {
    const std::unique_ptr<diagnosis::Diagnoser> built = make_diagnoser(scenario, spec, trim);
    return {built->target_names(), built->signal_names()};
  }
  YAML::Node node;
  MapReader params = params_of(scenario, spec, node);
  const model::TrimPoint own_trim = trim_of(scenario, spec, trim);
  return kind.names(params, DiagnoserContext{scenario, spec, &own_trim});
}

std::string resolved_diagnoser_params(const Scenario& scenario) {
  YAML::Emitter out;
  out << YAML::Comment("Each diagnoser's params with every key of its kind's table (fdisim)");
  out << YAML::BeginMap;
  for (const DiagnoserSpec& spec : scenario.diagnosers) {
    const DiagnoserKind* kind = find_diagnoser_kind(spec.kind);
    const YAML::Node node = YAML::Load(spec.params_yaml);
    out << YAML::Key << spec.name << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "kind" << YAML::Value << spec.kind;
    out << YAML::Key << "params" << YAML::Value;
    if (kind && kind->params.resolve) {
      MapReader params =
          Value(node, node.Mark(), scenario.source_path, "diagnosers." + spec.name + ".params")
              .as_map();
      out << YAML::Load(kind->params.resolve(params));
    } else {
      out << YAML::Flow << node;
    }
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace fdisim::config
