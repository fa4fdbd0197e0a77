// SPDX-License-Identifier: MIT
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

#include "numerics/units.h"

namespace fdisim::numerics {

/// Discrete first-order low-pass 1/(1 + tau s), tau = 1/(2 pi f_c), by exact discretisation of a
/// piecewise-constant input: y_k = y_{k-1} + a (x_k - y_{k-1}), a = 1 - exp(-2 pi f_c dt).
class LowPass {
 public:
  LowPass() = default;
  /// Throws std::invalid_argument naming `what` unless f_c > 0 and dt > 0.
  LowPass(double cutoff_hz, double dt_s, const char* what) {
    if (!(cutoff_hz > 0.0) || !(dt_s > 0.0) || !std::isfinite(cutoff_hz)) {
      throw std::invalid_argument(std::string(what) + ": expected a cut-off frequency > 0 Hz");
    }
    gain_ = 1.0 - std::exp(-2.0 * kPi * cutoff_hz * dt_s);
  }

  double step(double x) {
    y_ += gain_ * (x - y_);
    return y_;
  }
  void reset(double y) { y_ = y; }
  double value() const { return y_; }
  double gain() const { return gain_; }

 private:
  double gain_ = 1.0;
  double y_ = 0.0;
};

}  // namespace fdisim::numerics
