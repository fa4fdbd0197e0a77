// SPDX-License-Identifier: MIT
#include "runtime/component.h"

#include <stdexcept>

namespace fdisim::runtime {

Component::Component(std::string name, int rate_divider)
    : name_(std::move(name)), rate_divider_(rate_divider) {
  if (name_.empty()) throw std::invalid_argument("component name must not be empty");
  if (rate_divider_ < 1) {
    throw std::invalid_argument("component '" + name_ + "': rate_divider must be >= 1, found " +
                                std::to_string(rate_divider_));
  }
}

}  // namespace fdisim::runtime
