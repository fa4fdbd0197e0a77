// SPDX-License-Identifier: MIT
#include "dds/wiring.h"

#include "components/assembly.h"

namespace fdisim::dds {

const runtime::InProcessRunner::TopicInfo* Wiring::topic(const std::string& name) const {
  for (const auto& t : topics) {
    if (t.name == name) return &t;
  }
  return nullptr;
}

Wiring wiring_of(const config::Scenario& s, const model::TrimPoint& trim) {
  Wiring w;
  runtime::InProcessRunner runner(0);
  const assembly::BuildContext context{trim, ""};  // no record dir: the probe writes no files
  w.members = assembly::component_names(s, true);
  for (const std::string& name : w.members) {
    auto component = assembly::make_component(s, context, name);
    w.dividers[name] = component->rate_divider();
    runner.add(std::move(component));
  }
  runner.prepare();
  w.topics = runner.topic_infos();
  return w;
}

}  // namespace fdisim::dds
