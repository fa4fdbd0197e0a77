// SPDX-License-Identifier: MIT
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "components/record/fdi_scoring.h"
#include "components/record/record_sink.h"
#include "config/scenario.h"
#include "model/trim.h"
#include "runtime/component.h"
#include "runtime/membership.h"

// Which components a scenario runs, what each is on the bus, and how each is built. The
// in-process runner and every process of a launched run call these, so one process and many
// see the same dataflow and build identical components.
namespace fdisim::assembly {

/// What a diagnoser is called and can say, which a scheme fixes when it is built.
struct DiagnoserNames {
  std::string name;
  std::string kind;
  std::vector<std::string> targets;  ///< Diagnoser::target_names()
  std::vector<std::string> signals;  ///< Diagnoser::signal_names()
};

/// What a component needs besides the scenario.
struct BuildContext {
  model::TrimPoint trim;  ///< setup::trim_for(scenario), computed once by the caller
  /// The run directory, for a component whose declaration writes_files; empty: none writes
  /// files.
  std::string record_dir;
  /// Who takes part when, and which diagnoser is active (config::membership_of); it must
  /// outlive the components. nullptr: every diagnoser always, every excitation applied.
  const runtime::Membership* membership = nullptr;
  /// Where a recording component hands the rows it records (the in-process scoring);
  /// nullptr: nowhere. It must outlive the components.
  record::RecordSink* record_sink = nullptr;
  /// diagnoser_names(scenario, trim) if the caller has them (it must outlive the call);
  /// nullptr: the components that need them build them.
  const std::vector<DiagnoserNames>* diagnoser_names = nullptr;
};

/// Names of the components the scenario runs, in ascending name order.
std::vector<std::string> component_names(const config::Scenario& scenario);

/// What the component `name` is on the bus (runtime::ComponentDecl), computed from the
/// scenario without building it or any other component. Throws std::invalid_argument for a
/// name the scenario does not run (the message lists the names it does).
runtime::ComponentDecl declaration(const config::Scenario& scenario, const std::string& name);
/// The declarations of every component, in ascending name order.
std::vector<runtime::ComponentDecl> declarations(const config::Scenario& scenario);

/// Builds the component `name` of the scenario; its declaration() is declaration(scenario,
/// name). Throws std::invalid_argument for a name the scenario does not run or one fdisim has
/// no code for (a diagnoser of kind external).
std::unique_ptr<runtime::Component> make_component(const config::Scenario& scenario,
                                                   const BuildContext& context,
                                                   const std::string& name);

/// The names of every diagnoser of the scenario, in scenario order, from each one's params
/// (config::diagnoser_names: no scheme is built).
std::vector<DiagnoserNames> diagnoser_names(const config::Scenario& scenario,
                                            const model::TrimPoint& trim);

/// Indices (aircraft order) of the surfaces the scenario's mrac component drives; empty
/// without one. Throws std::invalid_argument when its group has no surface.
std::vector<int> mrac_surfaces(const config::Scenario& scenario);

/// The scenario's faults as the FDI scorer sees them (target, kind, window).
std::vector<record::ScoredFault> scored_faults(const config::Scenario& scenario);

}  // namespace fdisim::assembly
