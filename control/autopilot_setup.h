// SPDX-License-Identifier: MIT
#pragma once

#include "control/autopilot.h"
#include "plant/aircraft_params.h"
#include "plant/trim.h"

namespace fdisim::control {

/// The allocator's view of the aircraft's surfaces (name, group, moment effectiveness,
/// position limits), in aircraft order.
std::vector<AllocatedSurface> allocated_surfaces(const plant::AircraftParams& aircraft);

/// Autopilot parameters engaged at a trim point: surfaces from the aircraft, feed-forward
/// deflections, throttle and pitch from the trim, default gains. Validated by Autopilot.
Autopilot::Params autopilot_params_at_trim(const plant::AircraftParams& aircraft,
                                           const plant::TrimPoint& trim,
                                           const AutopilotReference& reference, double dt_s);

}  // namespace fdisim::control
