// SPDX-License-Identifier: MIT
#pragma once

#include <map>
#include <string>
#include <vector>

#include "config/scenario.h"
#include "runtime/in_process_runner.h"
#include "model/trim.h"

namespace fdisim::dds {

/// The dataflow of a scenario as every process of a launched run sees it: the members, who
/// publishes each topic at which divider, who consumes it. Built by connecting every component
/// the assembly makes to an InProcessRunner (so the same checks apply: one producer per topic,
/// one type, no loop of same-step edges).
struct Wiring {
  std::vector<std::string> members;               ///< component names, ascending
  std::map<std::string, int> dividers;            ///< member -> rate divider
  std::vector<runtime::InProcessRunner::TopicInfo> topics;

  const runtime::InProcessRunner::TopicInfo* topic(const std::string& name) const;
};

/// Throws runtime::WiringError for a dataflow that cannot run.
Wiring wiring_of(const config::Scenario& scenario, const model::TrimPoint& trim);

}  // namespace fdisim::dds
