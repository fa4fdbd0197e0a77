// SPDX-License-Identifier: MIT
#include "diagnosis/sfdi/weight_tuner.h"

#include <cmath>
#include <stdexcept>

namespace fdisim::diagnosis::sfdi {

void WeightTuner::add(const OutputVector& r) {
  for (int i = 0; i < kOutputs; ++i) {
    // A non-finite sample must not pass silently as "no constraint".
    const double a = std::isfinite(r[i]) ? std::abs(r[i]) : INFINITY;
    if (a > max_abs_[i]) max_abs_[i] = a;
  }
  ++samples_;
}

void WeightTuner::merge(const WeightTuner& other) {
  max_abs_ = max_abs_.cwiseMax(other.max_abs_);
  samples_ += other.samples_;
}

SfdiWeights WeightTuner::solve(double margin) const {
  if (!(margin > 0.0 && margin <= 1.0)) {
    throw std::invalid_argument("WeightTuner::solve: margin must be in (0, 1]");
  }
  if (samples_ == 0) throw std::logic_error("WeightTuner::solve: no fault-free samples");
  SfdiWeights w;
  for (int i = 0; i < kOutputs; ++i) {
    if (!(max_abs_[i] > 0.0)) {
      throw std::logic_error("WeightTuner::solve: channel " + std::to_string(i) +
                             " never left zero; Eq. (10) is unbounded there");
    }
    w.L[i] = margin / max_abs_[i];  // SFDI Eq. (10), exact
  }
  return w;
}

}  // namespace fdisim::diagnosis::sfdi
