// SPDX-License-Identifier: MIT
#pragma once

#include <map>
#include <string>
#include <vector>

#include "config/scenario.h"
#include "runtime/dataflow.h"

namespace fdisim::dds {

/// The dataflow of a scenario as every process of a launched run sees it: the members, who
/// publishes each topic at which divider, who consumes it. Computed from the members'
/// declarations alone (assembly::declarations), so no process builds a component it does not
/// run, and checked as `fdisim run` checks it (one producer per topic, one type, no loop of
/// same-step edges).
struct Wiring {
  std::vector<std::string> members;     ///< component names, ascending
  std::map<std::string, int> dividers;  ///< member -> rate divider
  std::vector<runtime::TopicInfo> topics;
  std::vector<runtime::ComponentDecl> declarations;  ///< per member, ascending name

  const runtime::TopicInfo* topic(const std::string& name) const;
  /// The declaration of a member; throws std::invalid_argument for another name.
  const runtime::ComponentDecl& declaration(const std::string& member) const;
};

/// Throws runtime::WiringError for a dataflow that cannot run.
Wiring wiring_of(const config::Scenario& scenario);

}  // namespace fdisim::dds
