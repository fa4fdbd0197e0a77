// SPDX-License-Identifier: MIT
// The scenario's `diagnosers:` list (docs/SCENARIO.md, Diagnosers).
#include <algorithm>
#include <string>
#include <vector>

#include "config/aircraft_entry.h"
#include "config/diagnoser_kinds.h"
#include "config/scenario.h"
#include "config/yaml_reader.h"
#include "model/aircraft_model.h"
#include "model/trim.h"

namespace fdisim::config {
namespace {

std::string join(const std::vector<std::string>& items) {
  std::string text;
  for (const std::string& item : items) text += (text.empty() ? "" : ", ") + item;
  return text;
}

std::string to_text(const YAML::Node& node) {
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

}  // namespace

namespace detail {

void read_diagnosers(const std::vector<Value>& items, Scenario& s) {
  const std::int64_t base_rate_hz = 1'000'000'000 / s.dt_ns;
  for (const Value& item : items) {
    MapReader map = item.as_map();
    DiagnoserSpec d;
    const Value name = map.value("name");
    d.name = name.as_name();
    if (d.name.find('-') != std::string::npos) {
      // It names the DDS topic rt/fdisim/diagnosis/<name>, whose grammar (DDS 1.4) has no '-'.
      name.fail("diagnoser name '" + d.name +
                "': letters, digits or '_' only (it names a DDS topic, where '-' is not allowed)");
    }
    for (const char* reserved : {"plant", "sensors", "autopilot", "recorder", "coordinator"}) {
      if (d.name == reserved) {
        name.fail("diagnoser name '" + d.name + "' is taken by a component; choose another");
      }
    }
    for (const DiagnoserSpec& other : s.diagnosers) {
      if (other.name == d.name) name.fail("duplicate diagnoser name '" + d.name + "'");
    }
    d.source_file = item.file();
    const Value kind = map.value("kind");
    d.kind = kind.as<std::string>();
    d.kind_line = kind.line();
    d.kind_column = kind.mark().column + 1;
    const DiagnoserKind* info = find_diagnoser_kind(d.kind);
    if (!info) {
      kind.fail("unknown diagnoser kind '" + d.kind +
                "' (known kinds: " + join(diagnoser_kind_names()) + ")");
    }
    if (const std::optional<Value> rate = map.find("rate_hz")) {
      const std::int64_t hz =
          rate->as<std::int64_t>(in_range(1, static_cast<double>(base_rate_hz)));
      if (base_rate_hz % hz != 0) {
        rate->fail("expected a rate that divides base_rate_hz (" + std::to_string(base_rate_hz) +
                   ") exactly, found " + std::to_string(hz));
      }
      d.rate_divider = static_cast<int>(base_rate_hz / hz);
    }
    if (const std::optional<Value> aircraft = map.find("aircraft")) {
      std::string path;
      d.aircraft = detail::with_surface_clones(detail::read_aircraft_entry(*aircraft, path),
                                               s.surface_clones);
      d.has_aircraft = true;
      detail::check_same_surfaces(*aircraft, d.aircraft, s.aircraft);
      try {  // refused here rather than when the run builds it
        (void)model::trim_straight_and_level(model::AircraftModel(d.aircraft), s.trim);
      } catch (const std::exception& e) {
        aircraft->fail("the diagnoser's aircraft does not trim at the scenario's flight point: " +
                       std::string(e.what()));
      }
    }
    if (std::optional<Value> params = map.find("params")) {
      MapReader reader = params->as_map();
      d.params_yaml =
          to_text(params->node().IsNull() ? YAML::Node(YAML::NodeType::Map) : params->node());
      d.params_line = params->line();
      info->make(reader, DiagnoserContext{s, d, nullptr});
    } else {
      d.params_yaml = "{}";
      const YAML::Node empty(YAML::NodeType::Map);
      MapReader reader = Value(empty, item.mark(), item.file(), item.path() + ".params").as_map();
      info->make(reader, DiagnoserContext{s, d, nullptr});
    }
    map.finish();
    s.diagnosers.push_back(d);
  }
}

void write_diagnosers(YAML::Emitter& out, const Scenario& s) {
  out << YAML::Key << "diagnosers" << YAML::Value << YAML::BeginSeq;
  const std::int64_t base_rate_hz = 1'000'000'000 / s.dt_ns;
  for (const DiagnoserSpec& d : s.diagnosers) {
    out << YAML::BeginMap;
    out << YAML::Key << "name" << YAML::Value << YAML::DoubleQuoted << d.name;
    out << YAML::Key << "kind" << YAML::Value << d.kind;
    out << YAML::Key << "rate_hz" << YAML::Value << std::to_string(base_rate_hz / d.rate_divider);
    // Only when given, so that a scenario without one keeps its text (and its run id).
    if (d.has_aircraft) {
      out << YAML::Key << "aircraft" << YAML::Value;
      detail::write_aircraft(out, d.aircraft);
    }
    out << YAML::Key << "params" << YAML::Value << YAML::Flow << YAML::Load(d.params_yaml);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
}

}  // namespace detail
}  // namespace fdisim::config
