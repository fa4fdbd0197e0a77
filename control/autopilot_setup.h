// SPDX-License-Identifier: MIT
#pragma once

#include "control/autopilot.h"
#include "model/aircraft_params.h"
#include "model/trim.h"

namespace fdisim::control {

/// The allocator's view of the aircraft's surfaces (name, group, moment effectiveness,
/// position limits), in aircraft order.
std::vector<AllocatedSurface> allocated_surfaces(const model::AircraftParams& aircraft);

/// Autopilot parameters engaged at a trim point: surfaces from the aircraft, feed-forward
/// deflections, throttle and pitch from the trim, default gains. Validated by Autopilot.
Autopilot::Params autopilot_params_at_trim(const model::AircraftParams& aircraft,
                                           const model::TrimPoint& trim,
                                           const AutopilotReference& reference, double dt_s);

}  // namespace fdisim::control
