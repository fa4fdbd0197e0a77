// SPDX-License-Identifier: MIT
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>

namespace fdisim::numerics {

/// Throws std::invalid_argument "what: field: expected EXPECTED, found FOUND": how the model
/// builders (numerics, diagnosis) refuse a bad dimension or index.
[[noreturn]] inline void fail_expected(const std::string& what, const std::string& field,
                                       const std::string& expected, long found) {
  std::ostringstream msg;
  msg << what << ": " << field << ": expected " << expected << ", found " << found;
  throw std::invalid_argument(msg.str());
}

}  // namespace fdisim::numerics
