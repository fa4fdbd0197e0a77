// SPDX-License-Identifier: MIT
#pragma once

// The SMAC-FDI aircraft for tests, read from the shipped file: the file is the one truth.

#include <string>

#include "config/scenario.h"
#include "model/aircraft_params.h"

namespace fdisim::testing {

inline const model::AircraftParams& smac_aircraft() {
  static const model::AircraftParams aircraft =
      config::load_aircraft(std::string(FDISIM_SOURCE_DIR) + "/deploy/aircraft/smac-fdi.yaml");
  return aircraft;
}

}  // namespace fdisim::testing
