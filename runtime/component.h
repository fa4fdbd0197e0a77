// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <string>

#include "runtime/component_decl.h"
#include "runtime/ports.h"

namespace fdisim::runtime {

/// A deployable component: a thin adapter that binds an algorithm block to topics.
/// Its ports are data (ComponentDecl), fixed at construction by the same function its kind
/// uses to declare it without being built. The runtime calls connect() once, then step(k) at
/// every base step k with k % rate_divider() == 0, in an order where every same-step producer
/// runs first. Components never look at clocks: k is the only time they know.
class Component {
 public:
  /// Throws std::invalid_argument for an empty name or a rate divider below 1.
  explicit Component(ComponentDecl declaration);
  virtual ~Component() = default;
  Component(const Component&) = delete;
  Component& operator=(const Component&) = delete;

  const std::string& name() const { return declaration_.name; }
  int rate_divider() const { return declaration_.rate_divider; }
  const ComponentDecl& declaration() const { return declaration_; }

  /// Takes the handle of every declared port (one member per topic in the subclass); the
  /// runtime has bound them all before (Ports::input, Ports::output).
  virtual void connect(Ports& ports) = 0;
  /// Computes step k from the inputs of the steps its edges declare, and publishes.
  virtual void step(std::int64_t k) = 0;
  /// Called before step k when the component joins the run at k after it was removed
  /// (runtime::Membership): it must start again from its initial state.
  virtual void rejoin(std::int64_t k) { (void)k; }
  /// Called once after the last step (flush files, close streams).
  virtual void finish() {}

 private:
  ComponentDecl declaration_;
};

}  // namespace fdisim::runtime
