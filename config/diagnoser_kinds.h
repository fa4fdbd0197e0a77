// SPDX-License-Identifier: MIT
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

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
  /// The initial trim; nullptr while the scenario is only being validated.
  const model::TrimPoint* trim = nullptr;
  /// The diagnoser's own step: spec.rate_divider * scenario.dt_ns [ns].
  std::int64_t dt_ns() const { return spec.rate_divider * scenario.dt_ns; }
};

/// A panel of the diagnoser's figure (`fdisim plot`): some of its signals on one axis.
struct DiagnoserPlot {
  std::string ylabel;
  std::vector<std::string> signals;  ///< names from Diagnoser::signal_names()
  double scale = 1.0;                ///< e.g. 180/pi to show radians in degrees
};

struct DiagnoserKind {
  std::string kind;         ///< the name scenarios use
  std::string description;  ///< one line, shown when a kind is unknown
  bool excites = false;     ///< publishes excitation.<name>, which the plant adds to a command
  /// Reads `params` (calling finish() on it); returns nullptr when context.trim is nullptr,
  /// the built scheme otherwise. Throws ConfigError for bad params.
  std::function<std::unique_ptr<diagnosis::Diagnoser>(MapReader& params,
                                                      const DiagnoserContext& context)>
      make;
  /// The figure's panels after the verdict panels; empty: one panel per signal (at most 8).
  std::vector<DiagnoserPlot> plots;
};

/// Adds a kind (a user's own scheme: docs/EXTENDING.md). Throws std::invalid_argument if the
/// name is taken or not a plain name.
void register_diagnoser_kind(DiagnoserKind kind);
/// The kind of that name, nullptr if none.
const DiagnoserKind* find_diagnoser_kind(const std::string& kind);
std::vector<std::string> diagnoser_kind_names();

/// Builds the instance `spec` of the scenario (its params re-read from spec.params_yaml).
std::unique_ptr<diagnosis::Diagnoser> make_diagnoser(const Scenario& scenario,
                                                     const DiagnoserSpec& spec,
                                                     const model::TrimPoint& trim);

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
