// SPDX-License-Identifier: MIT
// The constants of angle units, defined once: every file that converts degrees uses these.
#pragma once

namespace fdisim::numerics {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegToRad = kPi / 180.0;  ///< radians per degree
inline constexpr double kRadToDeg = 180.0 / kPi;  ///< degrees per radian

}  // namespace fdisim::numerics
