// SPDX-License-Identifier: MIT
#include "runtime/run_fingerprint.h"

#include <cstdio>

namespace fdisim::runtime {

std::string to_hex(std::uint64_t value) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(value));
  return text;
}

std::string RunFingerprint::hex() const { return to_hex(value()); }

}  // namespace fdisim::runtime
