// SPDX-License-Identifier: MIT
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <typeindex>
#include <vector>

#include "runtime/component_decl.h"

namespace fdisim::runtime {

/// A dataflow that cannot run: a topic without producer, two producers, a type clash, or a
/// loop of same-step edges (an algebraic loop).
class WiringError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One topic of a checked dataflow.
struct TopicInfo {
  std::string name;
  std::type_index type = typeid(void);
  std::string producer;  ///< empty: no component publishes it
  int producer_divider = 1;
  std::vector<std::string> consumers;  ///< component names, ascending, no duplicates
};

/// The dataflow of a set of components, from their declarations alone: who publishes and who
/// reads each topic, and the order one process steps them in.
struct Dataflow {
  std::vector<ComponentDecl> members;  ///< as given
  /// Member names in run order: Kahn's algorithm over same-step edges, ties broken by name, so
  /// the order the members were given never matters.
  std::vector<std::string> schedule;
  std::vector<TopicInfo> topics;  ///< ascending name

  const TopicInfo* topic(std::string_view name) const;
  const ComponentDecl* member(std::string_view name) const;
};

/// Checks the declarations (a producer for every required input, one producer per topic, one
/// type per topic, no loop of same-step edges) and orders them. Throws WiringError naming the
/// components (and the loop), std::invalid_argument for a bad declaration.
Dataflow check_dataflow(std::vector<ComponentDecl> components);

}  // namespace fdisim::runtime
