// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstdint>

#include "diagnosis/sfdi/observer_model.h"
#include "numerics/moving_average.h"

namespace fdisim::diagnosis::sfdi {

/// Weights L_i = 1 / gamma_i of SFDI Eq. (10), one per output channel in y order.
struct SfdiWeights {
  OutputVector L = OutputVector::Ones();
};

/// The moving average of the residuals, each channel on its own (SFDI Sec. 5.1: ten points).
using ResidualAverage = numerics::MovingAverage<kOutputs>;

/// SFDI Sec. 5.1 decision making: weighted residual w_i = L_i r_bar_i against the threshold 1;
/// a channel fires when |w_i| > threshold for `consecutive` samples in a row; the fault is
/// isolated to the channel that fires (of several at once, the larger |w_i|). With `latch`,
/// detection and isolation hold once declared, for ever (the paper's rule read literally; a
/// drifting fault would otherwise, through the closed loop, make other channels fire later).
/// Without it (ours, issue 21) the alarm is an episode: the isolation is held while it lasts,
/// and it ends when every |w_i| has stayed at or below the threshold for `release_samples`
/// samples in a row; a later fault then opens a new episode and is isolated as itself.
class DecisionLogic {
 public:
  struct Params {
    SfdiWeights weights;
    double threshold = 1.0;  ///< SFDI Sec. 5.2: set to 1
    int consecutive = 5;     ///< SFDI Sec. 5.1: five consecutive samples
    bool latch = true;
    /// Without latch: samples with every |w_i| <= threshold that end an alarm episode.
    int release_samples = 5;
    /// Isolation when a fault is declared: the channel with the largest |w_i| among all
    /// channels over the threshold at that sample (their runs need not be complete), not
    /// only among those whose run completed (residuals crossing close together).
    bool isolate_largest_exceeding = true;
  };
  struct Output {
    OutputVector weighted = OutputVector::Zero();  ///< L_i r_bar_i
    std::array<int, kOutputs> run_length{};        ///< consecutive samples above threshold
    bool fault_detected = false;
    int isolated = -1;      ///< channel index in y order, -1 none
    int quiet_samples = 0;  ///< samples in a row with every |w_i| <= threshold
  };

  explicit DecisionLogic(Params params);  // validates
  const Output& step(const OutputVector& filtered_residual);
  const Output& output() const { return out_; }
  const Params& params() const { return params_; }

 private:
  Params params_;
  Output out_;
};

}  // namespace fdisim::diagnosis::sfdi
