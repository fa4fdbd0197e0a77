// SPDX-License-Identifier: MIT
#include "control/autopilot_setup.h"

#include "model/rigid_body_state.h"

namespace fdisim::control {

std::vector<AllocatedSurface> allocated_surfaces(const model::AircraftParams& aircraft) {
  std::vector<AllocatedSurface> surfaces;
  surfaces.reserve(aircraft.surfaces.size());
  for (const model::SurfaceParams& s : aircraft.surfaces) {
    AllocatedSurface a;
    a.name = s.name;
    a.group = s.group;
    a.dCl = s.dCl;
    a.dCm = s.dCm;
    a.dCn = s.dCn;
    a.min_rad = s.min_rad;
    a.max_rad = s.max_rad;
    surfaces.push_back(a);
  }
  return surfaces;
}

Autopilot::Params autopilot_params_at_trim(const model::AircraftParams& aircraft,
                                           const model::TrimPoint& trim,
                                           const AutopilotReference& reference, double dt_s) {
  Autopilot::Params p;
  p.dt_s = dt_s;
  p.reference = reference;
  p.surfaces = allocated_surfaces(aircraft);
  p.trim_deflection_rad = trim.deflection_rad;
  p.trim_throttle = trim.throttle;
  p.trim_pitch_rad = model::euler_321_rad(trim.state.q_NB).y();
  return p;
}

}  // namespace fdisim::control
