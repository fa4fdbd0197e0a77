// SPDX-License-Identifier: MIT
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <typeindex>
#include <vector>

#include "runtime/channel.h"

namespace fdisim::runtime {

/// How an input relates to its producer's step (ARCHITECTURE.md, "Time").
enum class Edge {
  same_step,      ///< input of step k is the producer's output of step k (or its latest before)
  previous_step,  ///< the producer's latest output strictly before step k: cuts a feedback loop
};

/// Whether a missing producer is an error.
enum class Need { required, optional };

/// When a component reads an input. `while_active`: the producer is a diagnoser and the
/// component uses its sample only when that diagnoser is the active one at the sample's step
/// (runtime::Membership::active_at); a multi-process runtime then never waits for a shadow's
/// sample, so a shadow is not on the consumer's critical path. Such an input may be absent at
/// a step where its producer was a shadow even though the producer computed it: the component
/// must ignore a sample whose producer was not active at the sample's step (it would see it
/// in one process and maybe not in another).
enum class Use { always, while_active };

enum class Direction { input, output };

/// One port of a component, as data.
struct PortDecl {
  Direction direction = Direction::input;
  std::string topic;
  std::type_index type = typeid(void);
  Edge edge = Edge::same_step;  ///< inputs only
  Need need = Need::required;   ///< inputs only
  Use use = Use::always;        ///< inputs only
  /// Makes the in-process channel of the type (InProcessRunner).
  std::unique_ptr<ChannelBase> (*make_ring)() = nullptr;
};

bool operator==(const PortDecl& a, const PortDecl& b);

/// What a component is on the bus: its name, its rate, every port it has, and what a run must
/// give it. Each component kind computes its declaration from the scenario without being built
/// (components/assembly.h), so the wiring check and a multi-process runtime know every member
/// without building one; the component is built with the same declaration and its connect()
/// can take only the ports declared here (runtime::Ports).
struct ComponentDecl {
  ComponentDecl() = default;
  explicit ComponentDecl(std::string name_, int rate_divider_ = 1)
      : name(std::move(name_)), rate_divider(rate_divider_) {}

  std::string name;
  int rate_divider = 1;  ///< it runs at the base steps k with k % rate_divider == 0
  /// It writes files of its own into the run directory (the recorder's CSVs): a runtime hands
  /// it the run directory (assembly::BuildContext::record_dir).
  bool writes_files = false;
  std::vector<PortDecl> ports;  ///< in declaration order

  /// Declares an output of topic type T. Throws std::logic_error for a port declared twice.
  template <class T>
  ComponentDecl& output(std::string topic) {
    return add(Direction::output, std::move(topic), typeid(T), Edge::same_step, Need::required,
               Use::always, &make_ring<T>);
  }
  /// Declares an input of topic type T read over `edge`. Throws std::logic_error for a port
  /// declared twice.
  template <class T>
  ComponentDecl& input(std::string topic, Edge edge, Need need = Need::required,
                       Use use = Use::always) {
    return add(Direction::input, std::move(topic), typeid(T), edge, need, use, &make_ring<T>);
  }

  /// The port of that direction and topic, nullptr when there is none.
  const PortDecl* find(Direction direction, std::string_view topic) const;
  /// Whether it has an output (a component without one is a sink: it never enters the
  /// fingerprint).
  bool publishes() const;

 private:
  template <class T>
  static std::unique_ptr<ChannelBase> make_ring() {
    return std::make_unique<RingChannel<T>>();
  }
  ComponentDecl& add(Direction direction, std::string topic, std::type_index type, Edge edge,
                     Need need, Use use, std::unique_ptr<ChannelBase> (*make)());
};

bool operator==(const ComponentDecl& a, const ComponentDecl& b);
inline bool operator!=(const ComponentDecl& a, const ComponentDecl& b) { return !(a == b); }

/// Throws std::invalid_argument for an empty name or a rate divider below 1.
void check_declaration(const ComponentDecl& decl);

/// The demangled name of a type, for messages.
std::string type_name(std::type_index type);

}  // namespace fdisim::runtime
