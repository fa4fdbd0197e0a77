// SPDX-License-Identifier: MIT
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "config/scenario.h"
#include "components/record/fdi_scoring.h"
#include "runtime/component.h"
#include "runtime/membership.h"
#include "model/trim.h"

// Which components a scenario runs and how each is built. The in-process runner and every
// process of a launched run call these, so one process and many build identical components.
namespace fdisim::assembly {

/// What a component needs besides the scenario.
struct BuildContext {
  model::TrimPoint trim;   ///< setup::trim_for(scenario), computed once by the caller
  std::string record_dir;  ///< recorder output folder; empty: the recorder writes no files
  /// Who takes part when, and which diagnoser is active (config::membership_of); it must
  /// outlive the components. nullptr: every diagnoser always, every excitation applied.
  const runtime::Membership* membership = nullptr;
};

/// Names of the components the scenario runs (the recorder only when `with_recorder` and the
/// scenario enables it), in ascending name order.
std::vector<std::string> component_names(const config::Scenario& scenario, bool with_recorder);

/// Builds the component `name` of the scenario. Throws std::invalid_argument for a name the
/// scenario does not run (the message lists the names it does).
std::unique_ptr<runtime::Component> make_component(const config::Scenario& scenario,
                                                   const BuildContext& context,
                                                   const std::string& name);

/// Indices (aircraft order) of the surfaces the scenario's mrac component drives; empty
/// without one. Throws std::invalid_argument when its group has no surface.
std::vector<int> mrac_surfaces(const config::Scenario& scenario);

/// The scenario's faults as the FDI scorer sees them (target, kind, window).
std::vector<record::ScoredFault> scored_faults(const config::Scenario& scenario);

}  // namespace fdisim::assembly
