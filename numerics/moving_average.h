// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <sstream>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

namespace fdisim::numerics {

/// Mean of the last `window` samples of a fixed-size vector; until the window is full, the mean
/// of the samples seen so far. A ring buffer whose sum is recomputed from the buffer at every
/// step (in slot order), so no running sum drifts over a long run.
template <int N, int kMaxWindow = 64>
class MovingAverage {
 public:
  using Vector = Eigen::Matrix<double, N, 1>;
  static constexpr int max_window = kMaxWindow;

  /// Throws std::invalid_argument naming `what` unless 1 <= window <= kMaxWindow.
  MovingAverage(int window, const std::string& what) : window_(window) {
    if (window < 1 || window > kMaxWindow) {
      std::ostringstream msg;
      msg << what << " must be in [1, " << kMaxWindow << "], found " << window;
      throw std::invalid_argument(msg.str());
    }
  }

  Vector step(const Vector& x) {
    buffer_[static_cast<std::size_t>(next_)] = x;
    next_ = (next_ + 1) % window_;
    if (count_ < window_) ++count_;
    Vector sum = Vector::Zero();
    for (int i = 0; i < count_; ++i) sum += buffer_[static_cast<std::size_t>(i)];
    return sum / static_cast<double>(count_);
  }
  int window() const { return window_; }

 private:
  int window_;
  int count_ = 0;
  int next_ = 0;
  std::array<Vector, kMaxWindow> buffer_{};
};

}  // namespace fdisim::numerics
