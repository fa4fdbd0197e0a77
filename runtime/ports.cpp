// SPDX-License-Identifier: MIT
#include "runtime/ports.h"

#include "runtime/component.h"

namespace fdisim::runtime {
namespace {

const char* direction_name(Direction d) { return d == Direction::input ? "input" : "output"; }

}  // namespace

void Ports::connect(Component& component) {
  const ComponentDecl& decl = component.declaration();
  bindings_.clear();
  for (const PortDecl& port : decl.ports) bindings_.push_back(&bind(port));
  taken_.assign(decl.ports.size(), false);
  connecting_ = &decl;
  component.connect(*this);
  connecting_ = nullptr;
  for (std::size_t i = 0; i < decl.ports.size(); ++i) {
    if (!taken_[i]) {
      throw std::logic_error("component '" + decl.name + "' declares " +
                             direction_name(decl.ports[i].direction) + " '" + decl.ports[i].topic +
                             "' but its connect() does not take it");
    }
  }
}

Ports::Taken Ports::take(Direction direction, std::string_view topic, std::type_index type,
                         bool required) {
  if (connecting_ == nullptr) throw std::logic_error("a port is taken outside connect()");
  const ComponentDecl& decl = *connecting_;
  for (std::size_t i = 0; i < decl.ports.size(); ++i) {
    const PortDecl& port = decl.ports[i];
    if (port.direction != direction || port.topic != topic) continue;
    if (port.type != type) {
      throw std::logic_error("component '" + decl.name + "' takes " + direction_name(direction) +
                             " '" + port.topic + "' as " + type_name(type) + " but declares " +
                             type_name(port.type));
    }
    if (taken_[i]) {
      throw std::logic_error("component '" + decl.name + "' takes " + direction_name(direction) +
                             " '" + port.topic + "' twice");
    }
    taken_[i] = true;
    return Taken{bindings_[i], &port};
  }
  if (required) {
    throw std::logic_error("component '" + decl.name + "' takes " + direction_name(direction) +
                           " '" + std::string(topic) + "' that its declaration does not have");
  }
  return Taken{};
}

}  // namespace fdisim::runtime
