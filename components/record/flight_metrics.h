// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <limits>

#include "control/autopilot.h"

namespace fdisim::record {

/// How well the flight held its reference, from the true state: what the summary reports.
/// Errors count only after `transient_ns` (the initial settling is not held against it).
struct FlightMetrics {
  std::int64_t transient_ns = 20'000'000'000;  ///< [ns]
  control::AutopilotReference reference;
  std::int64_t samples = 0;  ///< samples after the transient
  double max_abs_altitude_error_m = 0.0;
  double max_abs_airspeed_error_mps = 0.0;
  double max_abs_heading_error_rad = 0.0;
  double max_abs_bank_rad = 0.0;
  double sum_sq_altitude_error = 0.0;
  double sum_sq_airspeed_error = 0.0;
  double min_altitude_m = std::numeric_limits<double>::infinity();
  double max_altitude_m = -std::numeric_limits<double>::infinity();

  void add(std::int64_t t_ns, double altitude_m, double airspeed_mps, double bank_rad,
           double heading_rad);
  double rms_altitude_error_m() const;
  double rms_airspeed_error_mps() const;
};

}  // namespace fdisim::record
