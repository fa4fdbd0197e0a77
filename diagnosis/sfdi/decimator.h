// SPDX-License-Identifier: MIT
#pragma once

#include "diagnosis/sfdi/sfdi_observer.h"

namespace fdisim::diagnosis::sfdi {

/// Anti-alias decimation in front of the observer: the mean of the `factor` base-rate samples
/// of each observer period (a boxcar filter, zero at multiples of the observer rate).
/// Stepped at the base rate; ready() every `factor`-th sample, then output() is the mean of
/// the last `factor` samples (measurements, deflections, throttle) and the sum restarts.
/// Not in the paper, whose flight data came at 0.1 s already filtered by the data system;
/// with point samples of the SMAC-FDI Table 1 noise at 10 Hz the residual noise is sqrt(factor)
/// times larger.
class Decimator {
 public:
  explicit Decimator(int factor);  // >= 1
  /// Adds one base-rate sample; returns true when a full period has been averaged.
  bool add(const SfdiObserver::Input& sample);
  const SfdiObserver::Input& output() const { return out_; }
  int factor() const { return factor_; }

 private:
  int factor_;
  int count_ = 0;
  SfdiObserver::Input sum_;
  SfdiObserver::Input out_;
  double heading_offset_sum_rad_ = 0.0;
};

}  // namespace fdisim::diagnosis::sfdi
