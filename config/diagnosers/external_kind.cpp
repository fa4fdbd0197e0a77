// SPDX-License-Identifier: MIT
// Kind `external` (docs/SCENARIO.md, "External diagnosers"; docs/PROTOCOL.md).
#include "config/diagnosers/external_kind.h"

#include <algorithm>
#include <memory>
#include <stdexcept>

#include "config/config_error.h"
#include "config/field_visitors.h"
#include "plant/sensor_suite.h"

namespace fdisim::config {
namespace {

constexpr std::size_t kMaxSignals = 48;  // msg::Diagnosis::signals

struct ExternalParams {
  std::vector<std::string> targets;
  std::vector<std::string> signals;
  std::vector<std::string> inputs{"sensor_readings"};
};

template <class V>
void visit_fields(V& v, ExternalParams& p) {
  v.field(fields::Field{"targets", "",
                        "what it may isolate: surfaces, sensor channels, redundant "
                        "sensors"}
              .must_be_given(),
          p.targets);
  v.field({"signals", "", "names of its signal columns (at most 48)"}, p.signals);
  v.field({"inputs", "",
           "topics it reads: sensor_readings, redundant_sensor_readings, "
           "actuator_commands, surface_deflections"},
          p.inputs);
}

bool is_target_name(const Scenario& s, const std::string& name) {
  for (const auto& surface : s.aircraft.surfaces) {
    if (surface.name == name) return true;
  }
  for (const auto& channel : model::kSensorChannelNames) {
    if (channel == name) return true;
  }
  for (const auto& extra : s.sensors.extra) {
    if (extra.name == name) return true;
  }
  return false;
}

// The names under `key` (read by the table): plain names, each listed once.
void check_names(MapReader& params, const std::string& key) {
  const std::optional<Value> given = params.find(key);
  if (!given) return;
  std::vector<std::string> names;
  for (const Value& v : given->as_sequence()) {
    const std::string name = v.as_name();
    if (std::find(names.begin(), names.end(), name) != names.end()) {
      v.fail("duplicate name '" + name + "' in " + key);
    }
    names.push_back(name);
  }
}

}  // namespace

ExternalDiagnoser::ExternalDiagnoser(std::string name, std::vector<std::string> targets,
                                     std::vector<std::string> signals,
                                     std::vector<std::string> inputs)
    : name_(std::move(name)),
      targets_(std::move(targets)),
      signals_(std::move(signals)),
      inputs_(std::move(inputs)) {}

void ExternalDiagnoser::step(const diagnosis::Observation&, diagnosis::Verdict&) {
  throw std::logic_error("diagnoser '" + name_ + "' is external: its own process steps it");
}

DiagnoserKind external_kind() {
  DiagnoserKind kind;
  kind.kind = kExternalKind;
  kind.description = "a process of your own that joins fdisim launch (docs/PROTOCOL.md)";
  kind.make = [](MapReader& params,
                 const DiagnoserContext& context) -> std::unique_ptr<diagnosis::Diagnoser> {
    ExternalParams p;
    read_fields(params, p);
    params.finish();
    const Value targets_value = params.value("targets");
    check_names(params, "targets");
    if (p.targets.empty()) targets_value.fail("expected at least one target name");
    for (const std::string& t : p.targets) {
      if (!is_target_name(context.scenario, t)) {
        targets_value.fail("target '" + t +
                           "' is neither a surface of the aircraft, a sensor "
                           "channel nor a redundant sensor of the scenario");
      }
    }
    check_names(params, "signals");
    if (p.signals.size() > kMaxSignals) {
      params.value("signals").fail(std::to_string(p.signals.size()) + " signals, at most " +
                                   std::to_string(kMaxSignals) + " fit a Diagnosis sample");
    }
    if (const std::optional<Value> given = params.find("inputs")) {
      std::vector<std::string> seen;
      for (const Value& v : given->as_sequence()) {
        const std::string topic = v.as_choice(kExternalInputs);
        if (std::find(seen.begin(), seen.end(), topic) != seen.end()) {
          v.fail("duplicate input '" + topic + "'");
        }
        seen.push_back(topic);
      }
      if (seen.empty()) given->fail("expected at least one input topic");
    }
    std::vector<std::string> ordered;  // kExternalInputs order: the order ports are declared
    for (const std::string& topic : kExternalInputs) {
      if (std::find(p.inputs.begin(), p.inputs.end(), topic) != p.inputs.end()) {
        ordered.push_back(topic);
      }
    }
    if (!context.trim) return nullptr;
    return std::make_unique<ExternalDiagnoser>(context.spec.name, std::move(p.targets),
                                               std::move(p.signals), std::move(ordered));
  };
  kind.params = table_params(ExternalParams{});
  return kind;
}

ExternalDiagnoser external_diagnoser(const Scenario& s, const DiagnoserSpec& spec) {
  if (spec.kind != kExternalKind) {
    throw std::invalid_argument("diagnoser '" + spec.name + "' is of kind " + spec.kind +
                                ", not external");
  }
  const model::TrimPoint unused;  // the kind reads its params only; a trim asks it to build
  const auto built = make_diagnoser(s, spec, unused);
  return static_cast<const ExternalDiagnoser&>(*built);
}

std::vector<const DiagnoserSpec*> external_diagnosers(const Scenario& s) {
  std::vector<const DiagnoserSpec*> found;
  for (const DiagnoserSpec& d : s.diagnosers) {
    if (d.kind == kExternalKind) found.push_back(&d);
  }
  return found;
}

void refuse_external_diagnosers(const Scenario& s, const std::string& what) {
  const std::vector<const DiagnoserSpec*> external = external_diagnosers(s);
  if (external.empty()) return;
  const DiagnoserSpec& d = *external.front();
  throw ConfigError(d.source_file.empty() ? s.source_path : d.source_file, d.kind_line,
                    d.kind_column, "diagnosers." + d.name + ".kind",
                    "diagnoser '" + d.name +
                        "' is external: it runs as a process of your own "
                        "that fdisim does not start, so " +
                        what +
                        " cannot run this scenario; use "
                        "fdisim launch and start the process yourself (docs/PROTOCOL.md)");
}

}  // namespace fdisim::config
