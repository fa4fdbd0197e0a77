// SPDX-License-Identifier: MIT
// Included by plant/aircraft_plant.h: the fixed-step RK4 on RigidBodyState.
#pragma once

#include "model/rigid_body_state.h"

namespace fdisim::plant {
namespace detail {

/// x + s * d, with the quaternion treated as a plain 4-vector (w, x, y, z).
inline model::RigidBodyState add_scaled(const model::RigidBodyState& x,
                                        const model::RigidBodyDerivative& d, double s) {
  model::RigidBodyState y;
  y.position_N_m = x.position_N_m + s * d.position_N_mps;
  y.velocity_B_mps = x.velocity_B_mps + s * d.velocity_B_mps2;
  y.q_NB = Eigen::Quaterniond(x.q_NB.w() + s * d.q_NB_dot[0], x.q_NB.x() + s * d.q_NB_dot[1],
                              x.q_NB.y() + s * d.q_NB_dot[2], x.q_NB.z() + s * d.q_NB_dot[3]);
  y.omega_B_radps = x.omega_B_radps + s * d.omega_B_radps2;
  return y;
}

}  // namespace detail

template <class F>
model::RigidBodyState rk4_step(const model::RigidBodyState& x, double h_s, F&& f) {
  const model::RigidBodyDerivative k1 = f(x, 0.0);
  const model::RigidBodyDerivative k2 = f(detail::add_scaled(x, k1, 0.5 * h_s), 0.5);
  const model::RigidBodyDerivative k3 = f(detail::add_scaled(x, k2, 0.5 * h_s), 0.5);
  const model::RigidBodyDerivative k4 = f(detail::add_scaled(x, k3, h_s), 1.0);

  // Weighted slope (k1 + 2 k2 + 2 k3 + k4) / 6, summed in a fixed order.
  model::RigidBodyDerivative slope;
  slope.position_N_mps =
      (k1.position_N_mps + 2.0 * k2.position_N_mps + 2.0 * k3.position_N_mps + k4.position_N_mps) /
      6.0;
  slope.velocity_B_mps2 = (k1.velocity_B_mps2 + 2.0 * k2.velocity_B_mps2 +
                           2.0 * k3.velocity_B_mps2 + k4.velocity_B_mps2) /
                          6.0;
  slope.q_NB_dot = (k1.q_NB_dot + 2.0 * k2.q_NB_dot + 2.0 * k3.q_NB_dot + k4.q_NB_dot) / 6.0;
  slope.omega_B_radps2 =
      (k1.omega_B_radps2 + 2.0 * k2.omega_B_radps2 + 2.0 * k3.omega_B_radps2 + k4.omega_B_radps2) /
      6.0;

  model::RigidBodyState y = detail::add_scaled(x, slope, h_s);
  // RK4 does not preserve |q| = 1; the drift per step is O(h^5), projected away here.
  y.q_NB.normalize();
  return y;
}

}  // namespace fdisim::plant
