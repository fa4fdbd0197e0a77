// SPDX-License-Identifier: MIT
#include "runtime/component_decl.h"

#include <cxxabi.h>
#include <cstdlib>
#include <stdexcept>

namespace fdisim::runtime {

bool operator==(const PortDecl& a, const PortDecl& b) {
  return a.direction == b.direction && a.topic == b.topic && a.type == b.type && a.edge == b.edge &&
         a.need == b.need && a.use == b.use;
}

bool operator==(const ComponentDecl& a, const ComponentDecl& b) {
  return a.name == b.name && a.rate_divider == b.rate_divider && a.writes_files == b.writes_files &&
         a.ports == b.ports;
}

ComponentDecl& ComponentDecl::add(Direction direction, std::string topic, std::type_index type,
                                  Edge edge, Need need, Use use,
                                  std::unique_ptr<ChannelBase> (*make)()) {
  if (find(direction, topic)) {
    throw std::logic_error("component '" + name + "' declares " +
                           (direction == Direction::input ? "input" : "output") + " '" + topic +
                           "' twice");
  }
  ports.push_back(PortDecl{direction, std::move(topic), type, edge, need, use, make});
  return *this;
}

const PortDecl* ComponentDecl::find(Direction direction, std::string_view topic) const {
  for (const PortDecl& p : ports) {
    if (p.direction == direction && p.topic == topic) return &p;
  }
  return nullptr;
}

bool ComponentDecl::publishes() const {
  for (const PortDecl& p : ports) {
    if (p.direction == Direction::output) return true;
  }
  return false;
}

void check_declaration(const ComponentDecl& d) {
  if (d.name.empty()) throw std::invalid_argument("component name must not be empty");
  if (d.rate_divider < 1) {
    throw std::invalid_argument("component '" + d.name + "': rate_divider must be >= 1, found " +
                                std::to_string(d.rate_divider));
  }
}

std::string type_name(std::type_index type) {
  int status = 0;
  char* demangled = abi::__cxa_demangle(type.name(), nullptr, nullptr, &status);
  std::string name = status == 0 && demangled ? demangled : type.name();
  std::free(demangled);
  return name;
}

}  // namespace fdisim::runtime
