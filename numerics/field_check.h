// SPDX-License-Identifier: MIT
#pragma once

#include <cmath>
#include <cstdio>
#include <iterator>
#include <string>

// How an integrity check names what it found (issue 24: a run ends at the first output that is
// not finite or not plausible, naming the field): "field = value (why)", and the first entry of
// a vector that is not finite. Shared by the plant's and the components' checks.
namespace fdisim::numerics {

inline std::string field_problem(const std::string& field, double value, const char* why) {
  char number[40];
  std::snprintf(number, sizeof number, "%g", value);
  return field + " = " + number + " (" + why + ")";
}

/// "" when every entry of `v` is finite, else the first one's problem; `names[i]` names v[i].
template <class V>
std::string first_not_finite(const char* const* names, const V& v) {
  for (int i = 0; i < static_cast<int>(std::size(v)); ++i) {
    if (!std::isfinite(v[i])) return field_problem(names[i], v[i], "not finite");
  }
  return "";
}

/// The same for entries named `prefix[i]`, the first `count` of `v`.
template <class V>
std::string first_not_finite(const std::string& prefix, const V& v, int count) {
  for (int i = 0; i < count; ++i) {
    if (!std::isfinite(v[i])) {
      return field_problem(prefix + "[" + std::to_string(i) + "]", v[i], "not finite");
    }
  }
  return "";
}

}  // namespace fdisim::numerics
