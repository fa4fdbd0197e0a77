// SPDX-License-Identifier: MIT
#include "plant/plant_integrity.h"

#include <cmath>

#include "numerics/field_check.h"

namespace fdisim::plant {
using numerics::field_problem;
using numerics::first_not_finite;

std::string first_implausible_field(const AircraftPlant::Output& out,
                                    const PlausibleBounds& bounds) {
  const model::RigidBodyState& x = out.state;
  static const char* const kPosition[] = {"north_m", "east_m", "down_m"};
  static const char* const kVelocity[] = {"u_mps", "v_mps", "w_mps"};
  static const char* const kRates[] = {"p_radps", "q_radps", "r_radps"};
  static const char* const kQuaternion[] = {"qx", "qy", "qz", "qw"};
  static const char* const kForce[] = {"fx_B_mps2", "fy_B_mps2", "fz_B_mps2"};
  for (std::string why :
       {first_not_finite(kPosition, x.position_N_m), first_not_finite(kVelocity, x.velocity_B_mps),
        first_not_finite(kRates, x.omega_B_radps), first_not_finite(kQuaternion, x.q_NB.coeffs()),
        first_not_finite(kForce, out.specific_force_B_mps2)}) {
    if (!why.empty()) return why;
  }
  if (std::string why = first_not_finite("deflection_rad", out.deflection_rad,
                                         static_cast<int>(out.deflection_rad.size()));
      !why.empty()) {
    return why;
  }
  if (!std::isfinite(out.throttle)) return field_problem("throttle", out.throttle, "not finite");
  if (!std::isfinite(out.air.airspeed_mps)) {
    return field_problem("airspeed_mps", out.air.airspeed_mps, "not finite");
  }
  const double speed = x.velocity_B_mps.norm();
  if (speed > bounds.max_speed_mps) {
    return field_problem("|velocity_B|", speed, "faster than the speed of sound");
  }
  for (int i = 0; i < 3; ++i) {
    if (std::abs(x.omega_B_radps[i]) > bounds.max_rate_radps) {
      return field_problem(kRates[i], x.omega_B_radps[i], "beyond any small aircraft's rate");
    }
  }
  const double q_error = std::abs(x.q_NB.norm() - 1.0);
  if (q_error > bounds.max_quaternion_error) {
    return field_problem("|q_NB| - 1", q_error, "the attitude quaternion lost its unit norm");
  }
  return "";
}

}  // namespace fdisim::plant
