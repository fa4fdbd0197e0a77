// SPDX-License-Identifier: MIT
// The first lines of the small scenarios the fault-reader tests write: the smac-fdi aircraft,
// the given sensors entry, and `faults:` last, so that a test's own lines start on line 10.
#pragma once

#include <string>

namespace fdisim::testing {

inline std::string fault_scenario_head(const std::string& sensors) {
  return "name: t\n"
         "aircraft: " +
         std::string(FDISIM_SOURCE_DIR) +
         "/deploy/aircraft/smac-fdi.yaml\n"
         "duration_s: 20\n"
         "seed: 3\n"
         "components:\n"
         "  plant: {}\n"
         "  sensors:\n"
         "    " +
         sensors +
         "\n"
         "faults:\n";
}

}  // namespace fdisim::testing
