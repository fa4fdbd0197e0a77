// SPDX-License-Identifier: MIT
#pragma once

// The SMAC-FDI aircraft for tests, read from the shipped file: the file is the one truth.

#include <string>

#include "components/config/scenario.h"
#include "plant/aircraft_params.h"

namespace fdisim::testing {

inline const plant::AircraftParams& smac_aircraft() {
  static const plant::AircraftParams aircraft =
      config::load_aircraft(std::string(FDISIM_SOURCE_DIR) + "/deploy/aircraft/smac-fdi.yaml");
  return aircraft;
}

}  // namespace fdisim::testing
