// SPDX-License-Identifier: MIT
#include "dds/wiring.h"

#include <stdexcept>

#include "components/assembly.h"

namespace fdisim::dds {

const runtime::TopicInfo* Wiring::topic(const std::string& name) const {
  for (const auto& t : topics) {
    if (t.name == name) return &t;
  }
  return nullptr;
}

const runtime::ComponentDecl& Wiring::declaration(const std::string& member) const {
  for (const auto& d : declarations) {
    if (d.name == member) return d;
  }
  throw std::invalid_argument("the run has no member '" + member + "'");
}

Wiring wiring_of(const config::Scenario& s) {
  const runtime::Dataflow flow = runtime::check_dataflow(assembly::declarations(s));
  Wiring w;
  w.declarations = flow.members;
  for (const runtime::ComponentDecl& d : w.declarations) {
    w.members.push_back(d.name);
    w.dividers[d.name] = d.rate_divider;
  }
  w.topics = flow.topics;
  return w;
}

}  // namespace fdisim::dds
