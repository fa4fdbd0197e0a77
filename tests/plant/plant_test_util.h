// SPDX-License-Identifier: MIT
// Small helpers shared by the plant tests.
#pragma once

#include "model/trim.h"
#include "plant/aircraft_plant.h"
#include "smac_aircraft.h"

namespace fdisim::plant::test {

/// Plant parameters for the SMAC aircraft starting at a straight-and-level trim.
inline AircraftPlant::Params trimmed_smac_plant(double airspeed_mps = 30.0) {
  AircraftPlant::Params p;
  p.aircraft = smac_aircraft();
  const model::AircraftModel model(p.aircraft);
  model::TrimRequest request;
  request.airspeed_mps = airspeed_mps;
  const model::TrimPoint trim = model::trim_straight_and_level(model, request);
  p.initial_state = trim.state;
  p.initial_deflection_rad = trim.deflection_rad;
  p.initial_throttle = trim.throttle;
  return p;
}

/// Holds the commands at the plant's initial deflections and throttle.
inline AircraftPlant::Input hold_initial(const AircraftPlant::Params& p) {
  AircraftPlant::Input in;
  in.command_rad = p.initial_deflection_rad;
  in.throttle_cmd = p.initial_throttle;
  return in;
}

/// The 13 states stacked (position, velocity, quaternion w x y z, omega).
inline Eigen::Matrix<double, 13, 1> stacked(const model::RigidBodyState& x) {
  Eigen::Matrix<double, 13, 1> s;
  s << x.position_N_m, x.velocity_B_mps, x.q_NB.w(), x.q_NB.vec(), x.omega_B_radps;
  return s;
}

}  // namespace fdisim::plant::test
