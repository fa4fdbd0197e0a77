// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <string>

#include "runtime/ports.h"

namespace fdisim::runtime {

/// A deployable component: a thin adapter that binds an algorithm block to topics.
/// The runtime calls connect() once, then step(k) at every base step k with
/// k % rate_divider() == 0, in an order where every same-step producer runs first.
/// Components never look at clocks: k is the only time they know.
class Component {
 public:
  Component(std::string name, int rate_divider);
  virtual ~Component() = default;
  Component(const Component&) = delete;
  Component& operator=(const Component&) = delete;

  const std::string& name() const { return name_; }
  int rate_divider() const { return rate_divider_; }

  /// Declares every input and output (one member per topic in the subclass).
  virtual void connect(Ports& ports) = 0;
  /// Computes step k from the inputs of the steps its edges declare, and publishes.
  virtual void step(std::int64_t k) = 0;
  /// Called before step k when the component joins the run at k after it was removed
  /// (runtime::Membership): it must start again from its initial state.
  virtual void rejoin(std::int64_t k) { (void)k; }
  /// Called once after the last step (flush files, close streams).
  virtual void finish() {}

 private:
  std::string name_;
  int rate_divider_;
};

}  // namespace fdisim::runtime
