// SPDX-License-Identifier: MIT
#include "plant/actuator.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace fdisim::plant {

Actuator::Actuator(const model::SurfaceParams& params, double dt_s, double initial_rad)
    : min_rad_(params.min_rad),
      max_rad_(params.max_rad),
      max_step_rad_(params.rate_limit_radps * dt_s),
      // Exact zero-order-hold discretisation of 1/(tau s + 1) over dt.
      lag_gain_(1.0 - std::exp(-dt_s / params.time_constant_s)),
      position_rad_(0.0) {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) {
    std::ostringstream msg;
    msg << "actuator '" << params.name << "': dt_s must be > 0, found " << dt_s;
    throw std::invalid_argument(msg.str());
  }
  if (!(params.min_rad < params.max_rad) || !(params.rate_limit_radps > 0.0) ||
      !(params.time_constant_s > 0.0)) {
    std::ostringstream msg;
    msg << "actuator '" << params.name << "': needs min_rad < max_rad, rate_limit_radps > 0 and "
        << "time_constant_s > 0, found " << params.min_rad << ", " << params.max_rad << ", "
        << params.rate_limit_radps << ", " << params.time_constant_s;
    throw std::invalid_argument(msg.str());
  }
  if (!std::isfinite(initial_rad)) {
    std::ostringstream msg;
    msg << "actuator '" << params.name << "': initial position must be finite, found "
        << initial_rad;
    throw std::invalid_argument(msg.str());
  }
  position_rad_ = std::clamp(initial_rad, min_rad_, max_rad_);
}

double Actuator::step(double command_rad) {
  // A non-finite command is ignored (the servo holds) so that bad data cannot poison the
  // rigid-body state; the autopilot's output validity is reported upstream.
  if (!std::isfinite(command_rad)) return position_rad_;
  const double delta =
      std::clamp(lag_gain_ * (command_rad - position_rad_), -max_step_rad_, max_step_rad_);
  position_rad_ = std::clamp(position_rad_ + delta, min_rad_, max_rad_);
  return position_rad_;
}

void Actuator::set_position(double position_rad) {
  if (!std::isfinite(position_rad)) return;
  position_rad_ = std::clamp(position_rad, min_rad_, max_rad_);
}

}  // namespace fdisim::plant
