// SPDX-License-Identifier: MIT
#pragma once

#include <Eigen/Core>

namespace fdisim::model {

/// Upper bound on control surfaces per aircraft (matches idl MAX_SURFACES).
inline constexpr int kMaxSurfaces = 12;

/// One value per control surface, in the aircraft file's surface order.
/// Fixed capacity: never allocates, so blocks can step without touching the heap.
using SurfaceVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxSurfaces, 1>;

}  // namespace fdisim::model
