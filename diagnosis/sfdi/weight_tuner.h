// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>

#include "diagnosis/sfdi/decision.h"

namespace fdisim::diagnosis::sfdi {

/// The threshold-tuning linear program of SFDI Eq. (10), solved exactly.
///
/// Eq. (10) maximises L_i subject to L_i > 0 and |L_i r_bar_i(k)| < 1 for every fault-free
/// sample k. The constraints of different channels do not share variables, so the program
/// splits into one problem per channel with one variable, whose feasible set is
/// 0 < L_i < 1 / max_k |r_bar_i(k)|. Its supremum is that bound, so no LP solver is needed:
/// the tuner keeps the running max of |r_bar_i| and returns L_i = margin / max_k |r_bar_i(k)|,
/// margin < 1 turning the open bound into a feasible point with head room for runs not seen
/// in tuning.
class WeightTuner {
 public:
  /// Adds one fault-free moving-averaged residual sample r_bar(k).
  void add(const OutputVector& filtered_residual);
  /// Combines the samples of another tuner (another fault-free run).
  void merge(const WeightTuner& other);
  /// L_i = margin / max_k |r_bar_i(k)|. Throws std::logic_error if no sample was added or a
  /// channel never moved (its max is 0: the constraint set is unbounded), and
  /// std::invalid_argument unless 0 < margin <= 1.
  SfdiWeights solve(double margin) const;

  const OutputVector& max_abs() const { return max_abs_; }
  std::int64_t samples() const { return samples_; }

 private:
  OutputVector max_abs_ = OutputVector::Zero();
  std::int64_t samples_ = 0;
};

}  // namespace fdisim::diagnosis::sfdi
