// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>

#include "diagnosis/sfdi/observer_model.h"

namespace fdisim::diagnosis::sfdi {

/// The fault-free offset of each moving-averaged residual (ours, issue 21; not in the paper).
/// The diagnoser's model is off the truth's (model uncertainty, a dispersed aircraft file), so
/// at any trim its integrators settle on constant offsets that look like small sensor biases
/// (on a calm-air tuning flight at 34 m/s: airspeed -3.7 m/s, ax 0.31 m/s^2, steady over
/// 400 s). The baseline b_i estimates them and the decision judges r_bar_i - b_i:
///   b_i += g_k (r_bar_i,k - b_i),  g_k = max(1 / n_k, dt / tau)     (derived: an exponential
/// mean started as a running mean, n_k the samples since `start_steps`), held while `frozen`
/// (an alarm: the fault must not be learnt) and clamped to |L_i b_i| <= max_weighted < 1, so
/// that a fault learnt before its detection (one active during the warm-up) can never hold an
/// alarm after it ends, and a fault larger than (1 + max_weighted) / L_i is never absorbed.
class ResidualBaseline {
 public:
  struct Params {
    double tau_steps = 300.0;   ///< the exponential mean's time constant [observer steps]
    int start_steps = 20;       ///< steps of the start-up transient before the mean starts
    double max_weighted = 0.8;  ///< |L_i b_i| at most this (in (0, 1))
    OutputVector L = OutputVector::Ones();  ///< the decision's weights (SfdiWeights::L)
  };

  explicit ResidualBaseline(Params params);  // validates
  /// Adds this step's moving-averaged residual (unless frozen) and returns r_bar - b.
  OutputVector step(const OutputVector& filtered_residual, bool frozen);
  const OutputVector& baseline() const { return b_; }

 private:
  Params params_;
  OutputVector b_ = OutputVector::Zero();
  std::int64_t steps_ = 0, samples_ = 0;
};

}  // namespace fdisim::diagnosis::sfdi
