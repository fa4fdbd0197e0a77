// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

namespace fdisim::record {

/// How well a run held its pitch attitude, from the true state (issue 23): the tracking error
/// e = theta - theta_ref of the loop that flies the elevators (the MRAC with a `hold`
/// reference, or the plain autopilot; theta_ref: the trim pitch).
/// - rms_rad, peak_rad: rms and max |e| from the first failure on (the whole run without one);
/// - settled_rad: per failure, the max |e| from 5 s after it (`settle_ns`) to the next failure
///   or the run's end, the largest over the failures (docs/schemes/mrac.md: "from 5 s after
///   each failure"); absent without a failure, or when no sample falls in such a window;
/// - lost: loss of control, |e| >= `loss_rad` (0.1 rad) at any time of the run, or a pitch
///   that is not finite; lost_ns: the first such sample.
class PitchTracking {
 public:
  struct Params {
    double reference_rad = 0.0;
    std::vector<std::int64_t> failure_starts_ns;  ///< ascending
    std::int64_t settle_ns = 5'000'000'000;
    double loss_rad = 0.1;
  };

  /// Throws std::invalid_argument for failure starts that are not ascending, settle_ns < 0
  /// or loss_rad <= 0.
  explicit PitchTracking(Params params);

  /// One sample of the true pitch at t_ns; samples come in time order.
  void add(std::int64_t t_ns, double pitch_rad);

  const Params& params() const { return p_; }
  std::int64_t samples() const { return samples_; }  ///< from the first failure on
  double from_s() const;                             ///< the first failure's start, 0 without one
  double rms_rad() const;
  double peak_rad() const { return peak_; }
  std::optional<double> settled_rad() const;
  bool lost() const { return lost_ns_.has_value(); }
  std::optional<std::int64_t> lost_ns() const { return lost_ns_; }

 private:
  Params p_;
  std::int64_t samples_ = 0;
  double sum_sq_ = 0.0;
  double peak_ = 0.0;
  std::vector<std::optional<double>> settled_;  // per failure
  std::optional<std::int64_t> lost_ns_;
};

}  // namespace fdisim::record
