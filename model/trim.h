// SPDX-License-Identifier: MIT
#pragma once

#include "fields/field.h"
#include "model/aircraft_model.h"

namespace fdisim::model {

/// A straight-and-level trim request.
struct TrimRequest {
  double airspeed_mps = 30.0;  ///< V_T [m/s]
  double altitude_m = 100.0;   ///< [m]
  double heading_rad = 0.0;    ///< [rad]
};

template <class V>
void visit_fields(V& v, TrimRequest& t) {
  v.field({"airspeed_mps", "m/s", "true airspeed V_T", fields::positive()}, t.airspeed_mps);
  v.field({"altitude_m", "m", "altitude"}, t.altitude_m);
  v.field(fields::Field{"heading_deg", "deg", "heading", fields::in_range(-360, 360)}.scaled(
              3.14159265358979323846 / 180.0),
          t.heading_rad);
}

/// The trim solution: state plus surface deflections and throttle.
struct TrimPoint {
  RigidBodyState state;
  SurfaceVector deflection_rad;
  double throttle = 0.0;
  double alpha_rad = 0.0;
  double residual_norm = 0.0;  ///< norm of the body accelerations left over [m/s^2, rad/s^2]
};

/// Solves for alpha (= pitch), the elevator-group deflection (symmetric), the aileron-group
/// deflection (differential, usually ~0), the rudder-group deflection and throttle such that all
/// linear and angular accelerations vanish in wings-level flight at the requested airspeed and
/// altitude with no wind. Newton iteration with a finite-difference Jacobian.
/// Throws std::runtime_error if it does not converge or the throttle or a surface would be
/// outside its limits (message says which).
TrimPoint trim_straight_and_level(const AircraftModel& model, const TrimRequest& request);

}  // namespace fdisim::model
