// SPDX-License-Identifier: MIT
#pragma once

#include "model/aircraft_params.h"

namespace fdisim::plant {

/// One surface actuator, advanced once per base step: exact zero-order-hold solution of
/// the first-order lag 1/(tau s + 1), then the rate limit, then the position limits.
class Actuator {
 public:
  Actuator(const model::SurfaceParams& params, double dt_s, double initial_rad);

  /// Position after one step with `command_rad` held over it [rad].
  double step(double command_rad);
  /// Forces the position (a stuck or jumped surface); limits still apply.
  void set_position(double position_rad);
  double position() const { return position_rad_; }

 private:
  double min_rad_, max_rad_, max_step_rad_, lag_gain_;
  double position_rad_;
};

}  // namespace fdisim::plant
