// SPDX-License-Identifier: MIT
#include "model/rigid_body_state.h"
#include "numerics/units.h"

#include <algorithm>
#include <cmath>

namespace fdisim::model {
namespace {
using fdisim::numerics::kPi;
}  // namespace

Eigen::Vector3d euler_321_rad(const Eigen::Quaterniond& q_NB) {
  const double w = q_NB.w(), x = q_NB.x(), y = q_NB.y(), z = q_NB.z();
  const double roll = std::atan2(2.0 * (w * x + y * z), 1.0 - 2.0 * (x * x + y * y));
  // Clamped: rounding can push the argument just past +-1 at +-90 deg pitch.
  const double pitch = std::asin(std::clamp(2.0 * (w * y - z * x), -1.0, 1.0));
  double yaw = std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
  if (yaw <= -kPi) yaw += 2.0 * kPi;  // atan2 may return -pi; the range is (-pi, pi]
  return {roll, pitch, yaw};
}

Eigen::Quaterniond quaternion_from_euler_321(double roll_rad, double pitch_rad, double yaw_rad) {
  // q_NB = q_z(yaw) * q_y(pitch) * q_x(roll), written out.
  const double cr = std::cos(0.5 * roll_rad), sr = std::sin(0.5 * roll_rad);
  const double cp = std::cos(0.5 * pitch_rad), sp = std::sin(0.5 * pitch_rad);
  const double cy = std::cos(0.5 * yaw_rad), sy = std::sin(0.5 * yaw_rad);
  return Eigen::Quaterniond(cy * cp * cr + sy * sp * sr,   // w
                            cy * cp * sr - sy * sp * cr,   // x
                            cy * sp * cr + sy * cp * sr,   // y
                            sy * cp * cr - cy * sp * sr);  // z
}

}  // namespace fdisim::model
