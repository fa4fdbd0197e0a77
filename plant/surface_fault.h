// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <vector>

namespace fdisim::plant {

/// A surface that freezes at `angle_rad` for steps [start_step, end_step), then follows its
/// command again. end_step = INT64_MAX means the fault never ends. Times are integer steps;
/// the scenario reader converts seconds once.
struct StuckSurfaceFault {
  int surface = -1;              ///< index into AircraftParams::surfaces
  double angle_rad = 0.0;        ///< [rad]
  std::int64_t start_step = 0;
  std::int64_t end_step = INT64_MAX;

  bool active_at(std::int64_t k) const { return k >= start_step && k < end_step; }
};

}  // namespace fdisim::plant
