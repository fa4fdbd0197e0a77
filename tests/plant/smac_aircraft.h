// SPDX-License-Identifier: MIT
// The SMAC-FDI aircraft for the plant tests: read from deploy/aircraft/smac-fdi.yaml.
#pragma once

#include <string>

#include "model/aircraft_params.h"
#include "numerics/units.h"
#include "tests/support/smac_aircraft.h"

namespace fdisim::plant::test {

using fdisim::numerics::kDegToRad;
using fdisim::numerics::kPi;

inline model::AircraftParams smac_aircraft() { return fdisim::testing::smac_aircraft(); }

/// A surface with the aircraft's actuator (limits, rate, lag) and no aerodynamic effect.
inline model::SurfaceParams smac_surface(const std::string& name, const std::string& group) {
  model::SurfaceParams s = smac_aircraft().surfaces.front();
  s.name = name;
  s.group = group;
  s.dCX = s.dCY = s.dCZ = s.dCl = s.dCm = s.dCn = 0.0;
  return s;
}

}  // namespace fdisim::plant::test
