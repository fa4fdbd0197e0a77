// SPDX-License-Identifier: MIT
#include "diagnosis/sfdi/decimator.h"

#include <cmath>
#include <stdexcept>

namespace fdisim::diagnosis::sfdi {

Decimator::Decimator(int factor) : factor_(factor) {
  if (factor < 1) throw std::invalid_argument("sfdi.decimation_factor must be >= 1");
}

bool Decimator::add(const SfdiObserver::Input& s) {
  if (count_ == 0) {
    sum_ = s;
    heading_offset_sum_rad_ = 0.0;
  } else {
    sum_.y_m += s.y_m;
    if (sum_.deflection_rad.size() == s.deflection_rad.size()) {
      sum_.deflection_rad += s.deflection_rad;
    } else {
      // A malformed sample poisons the period; the observer reports it as invalid.
      sum_.deflection_rad.resize(0);
    }
    sum_.throttle += s.throttle;
    sum_.attitude_rad += s.attitude_rad;
    // Heading: the mean of the wrapped offsets from the period's first sample (no jump of
    // 2 pi inside a period).
    heading_offset_sum_rad_ += std::remainder(s.heading_rad - sum_.heading_rad, 2.0 * M_PI);
  }
  if (++count_ < factor_) return false;
  const double inv = 1.0 / factor_;
  out_.y_m = sum_.y_m * inv;
  out_.deflection_rad = sum_.deflection_rad * inv;
  out_.throttle = sum_.throttle * inv;
  out_.attitude_rad = sum_.attitude_rad * inv;
  out_.heading_rad = std::remainder(sum_.heading_rad + heading_offset_sum_rad_ * inv, 2.0 * M_PI);
  count_ = 0;
  return true;
}

}  // namespace fdisim::diagnosis::sfdi
