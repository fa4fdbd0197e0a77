// SPDX-License-Identifier: MIT
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "config/field_visitors.h"
#include "config/scenario.h"
#include "config/yaml_reader.h"
#include "diagnosis/diagnoser.h"
#include "model/trim.h"

// The diagnoser kinds a scenario may name. Each kind has one reader that parses its `params`
// map strictly into the scheme's Params and, given a trim point, builds the scheme: the same
// code validates at load time (no trim yet) and builds later, so they cannot disagree.
namespace fdisim::config {

/// What a kind needs to build one diagnoser instance.
struct DiagnoserContext {
  const Scenario& scenario;
  const DiagnoserSpec& spec;
  /// The initial trim of the diagnoser's aircraft (aircraft()) at the scenario's flight point;
  /// nullptr while the scenario is only being validated.
  const model::TrimPoint* trim = nullptr;
  /// The aircraft the diagnoser models: its own (`aircraft:` of its entry) or, not given, the
  /// scenario's. A kind reads the aircraft here, never from scenario.aircraft.
  const model::AircraftParams& aircraft() const {
    return spec.has_aircraft ? spec.aircraft : scenario.aircraft;
  }
  /// The diagnoser's own step: spec.rate_divider * scenario.dt_ns [ns].
  std::int64_t dt_ns() const { return spec.rate_divider * scenario.dt_ns; }
};

/// A panel of the diagnoser's figure (`fdisim plot`): some of its signals on one axis.
struct DiagnoserPlot {
  std::string ylabel;
  std::vector<std::string> signals;  ///< names from Diagnoser::signal_names()
  double scale = 1.0;                ///< e.g. 180/pi to show radians in degrees
};

/// A kind's `params` declared by a field table (components/config/field_visitors.h): what
/// `fdisim describe KIND` and docs/SCENARIO.md show, and the resolved params of a run.
struct KindParams {
  /// Keys, defaults, units, ranges, docs and presets; empty: the kind declares no table.
  std::function<ParamsTable()> table;
  /// The table's every key with the value it takes from `params` (preset and defaults
  /// filled in), as a YAML map. Not in the run id: the resolved scenario keeps params as given.
  std::function<std::string(MapReader& params)> resolve;
};

/// KindParams of a struct with a table and presets (the first the default): the kind's reader
/// calls read_preset_fields(params, presets).
template <class S>
KindParams table_params(const std::vector<fields::Preset<S>>& presets) {
  KindParams k;
  k.table = [&presets] { return params_table(presets); };
  k.resolve = [&presets](MapReader& params) {
    std::string preset;
    const S value = read_preset_fields(params, presets, &preset);
    return write_preset_fields(preset, value);
  };
  return k;
}

/// KindParams of a struct with a table and no presets: the kind's reader calls
/// read_fields(params, value) over `defaults`.
template <class S>
KindParams table_params(S defaults) {
  KindParams k;
  k.table = [defaults] { return params_table(defaults); };
  k.resolve = [defaults](MapReader& params) {
    S value = defaults;
    read_fields(params, value);
    YAML::Emitter out;
    out << YAML::BeginMap;
    FieldWriter writer(out);
    visit_fields(writer, value);
    out << YAML::EndMap;
    return std::string(out.c_str());
  };
  return k;
}

struct DiagnoserKind {
  std::string kind;         ///< the name scenarios use
  std::string description;  ///< one line, shown when a kind is unknown
  bool excites = false;     ///< publishes excitation/<name>, which the plant adds to a command
  /// Reads `params` (calling finish() on it); returns nullptr when context.trim is nullptr,
  /// the built scheme otherwise. Throws ConfigError for bad params.
  std::function<std::unique_ptr<diagnosis::Diagnoser>(MapReader& params,
                                                      const DiagnoserContext& context)>
      make;
  /// The figure's panels after the verdict panels; empty: one panel per signal (at most 8).
  std::vector<DiagnoserPlot> plots;
  /// Its params table (table_params); a kind without one is described by `description` only.
  KindParams params;
  /// The targets and signals of the instance `make` builds (context.trim set), from its params
  /// alone: nothing is built (no filter designed). Empty (a user's kind may leave it): the
  /// instance is built once to ask it.
  std::function<diagnosis::DiagnoserNames(MapReader& params, const DiagnoserContext& context)>
      names;
};

/// Adds a kind (a user's own scheme: docs/EXTENDING.md). Throws std::invalid_argument if the
/// name is taken or not a plain name.
void register_diagnoser_kind(DiagnoserKind kind);
/// The kind of that name, nullptr if none.
const DiagnoserKind* find_diagnoser_kind(const std::string& kind);
std::vector<std::string> diagnoser_kind_names();

/// Builds the instance `spec` of the scenario (its params re-read from spec.params_yaml).
/// `trim` is the truth's (setup::trim_for); a diagnoser with an aircraft of its own is built
/// at its own aircraft's trim of the same flight point instead.
std::unique_ptr<diagnosis::Diagnoser> make_diagnoser(const Scenario& scenario,
                                                     const DiagnoserSpec& spec,
                                                     const model::TrimPoint& trim);

/// What the instance `spec` can say (its kind's names(), or the built instance's), at the
/// truth's `trim` (a diagnoser with an aircraft of its own at its own trim, as make_diagnoser).
diagnosis::DiagnoserNames diagnoser_names(const Scenario& scenario, const DiagnoserSpec& spec,
                                          const model::TrimPoint& trim);

/// Every diagnoser's params with each key of its kind's table filled in (preset and defaults),
/// as YAML: `<name>: {kind: K, params: {...}}`; a kind without a table keeps its params as
/// given. Written beside the resolved scenario (diagnoser_params.yaml), never into it: the run
/// id hashes the scenario's text, where params stay as given.
std::string resolved_diagnoser_params(const Scenario& scenario);

namespace detail {
/// The built-in kinds, registered on first use of the registry (diagnoser_builtin_kinds.cpp).
void add_builtin_diagnoser_kinds(std::vector<DiagnoserKind>& kinds);
/// The scenario's `diagnosers:` list (diagnosers_file.cpp); load_scenario and to_yaml call them.
void read_diagnosers(const std::vector<Value>& items, Scenario& scenario);
void write_diagnosers(YAML::Emitter& out, const Scenario& scenario);
/// `active_diagnoser:` and `diagnoser_changes:` (diagnoser_changes_file.cpp), after the
/// diagnosers; validated against them (a change that cannot apply is refused at its item).
void read_diagnoser_changes(MapReader& root, Scenario& scenario);
void write_diagnoser_changes(YAML::Emitter& out, const Scenario& scenario);
}  // namespace detail

}  // namespace fdisim::config
