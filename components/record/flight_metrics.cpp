// SPDX-License-Identifier: MIT
#include "components/record/flight_metrics.h"

#include <algorithm>
#include <cmath>

namespace fdisim::record {

void FlightMetrics::add(std::int64_t t_ns, double altitude_m, double airspeed_mps, double bank_rad,
                        double heading_rad) {
  min_altitude_m = std::min(min_altitude_m, altitude_m);
  max_altitude_m = std::max(max_altitude_m, altitude_m);
  if (t_ns < transient_ns) return;
  const double dh = altitude_m - reference.altitude_m;
  const double dv = airspeed_mps - reference.airspeed_mps;
  const double dpsi = std::remainder(heading_rad - reference.heading_rad, 2.0 * M_PI);
  ++samples;
  max_abs_altitude_error_m = std::max(max_abs_altitude_error_m, std::abs(dh));
  max_abs_airspeed_error_mps = std::max(max_abs_airspeed_error_mps, std::abs(dv));
  max_abs_heading_error_rad = std::max(max_abs_heading_error_rad, std::abs(dpsi));
  max_abs_bank_rad = std::max(max_abs_bank_rad, std::abs(bank_rad));
  sum_sq_altitude_error += dh * dh;
  sum_sq_airspeed_error += dv * dv;
}

double FlightMetrics::rms_altitude_error_m() const {
  return samples ? std::sqrt(sum_sq_altitude_error / static_cast<double>(samples)) : 0.0;
}

double FlightMetrics::rms_airspeed_error_mps() const {
  return samples ? std::sqrt(sum_sq_airspeed_error / static_cast<double>(samples)) : 0.0;
}

}  // namespace fdisim::record
