// SPDX-License-Identifier: MIT
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace fdisim::model {

/// The 13 rigid-body states. N is the local north-east-down frame, B the body frame
/// (x forward, y right wing, z down).
struct RigidBodyState {
  Eigen::Vector3d position_N_m = Eigen::Vector3d::Zero();  ///< NED position [m] (z = -altitude)
  Eigen::Vector3d velocity_B_mps =
      Eigen::Vector3d::Zero();  ///< u, v, w: velocity over ground in B [m/s]
  Eigen::Quaterniond q_NB = Eigen::Quaterniond::Identity();  ///< unit quaternion, v_N = q_NB * v_B
  Eigen::Vector3d omega_B_radps = Eigen::Vector3d::Zero();   ///< p, q, r [rad/s]
};

/// Time derivative of RigidBodyState (quaternion derivative as 4 coefficients w, x, y, z).
struct RigidBodyDerivative {
  Eigen::Vector3d position_N_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_B_mps2 = Eigen::Vector3d::Zero();
  Eigen::Vector4d q_NB_dot = Eigen::Vector4d::Zero();  ///< (w, x, y, z) per second
  Eigen::Vector3d omega_B_radps2 = Eigen::Vector3d::Zero();
};

/// Roll, pitch, yaw (3-2-1 Euler angles) of q_NB [rad]; yaw in (-pi, pi].
Eigen::Vector3d euler_321_rad(const Eigen::Quaterniond& q_NB);

/// q_NB from roll, pitch, yaw (3-2-1) [rad].
Eigen::Quaterniond quaternion_from_euler_321(double roll_rad, double pitch_rad, double yaw_rad);

}  // namespace fdisim::model
