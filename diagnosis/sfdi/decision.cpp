// SPDX-License-Identifier: MIT
#include "diagnosis/sfdi/decision.h"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace fdisim::diagnosis::sfdi {

DecisionLogic::DecisionLogic(Params params) : params_(std::move(params)) {
  if (!(params_.threshold > 0.0) || !std::isfinite(params_.threshold)) {
    throw std::invalid_argument("sfdi.threshold must be > 0 and finite");
  }
  if (params_.consecutive < 1) throw std::invalid_argument("sfdi.consecutive must be >= 1");
  if (params_.release_samples < 1) {
    throw std::invalid_argument("sfdi.release_samples must be >= 1");
  }
  if (!((params_.weights.L.array() > 0.0).all() && params_.weights.L.allFinite())) {
    throw std::invalid_argument("sfdi.weights.L must be > 0 and finite (SFDI Eq. 10: L_i > 0)");
  }
}

const DecisionLogic::Output& DecisionLogic::step(const OutputVector& filtered_residual) {
  out_.weighted = params_.weights.L.cwiseProduct(filtered_residual);
  int fired = -1;
  bool quiet = true;
  for (int i = 0; i < kOutputs; ++i) {
    quiet = quiet && !(std::abs(out_.weighted[i]) > params_.threshold);
    int& run = out_.run_length[static_cast<std::size_t>(i)];
    // A NaN residual never counts as an exceedance (and breaks a run).
    run = std::abs(out_.weighted[i]) > params_.threshold ? run + 1 : 0;
    if (run >= params_.consecutive &&
        (fired < 0 || std::abs(out_.weighted[i]) > std::abs(out_.weighted[fired]))) {
      fired = i;
    }
  }
  out_.quiet_samples = quiet ? out_.quiet_samples + 1 : 0;
  if (out_.fault_detected) {
    if (params_.latch || out_.quiet_samples < params_.release_samples) return out_;
    // The evidence has gone: the episode ends (ours, issue 21). The runs are all 0 here, so
    // a new episode needs `consecutive` fresh samples over the threshold.
    out_.fault_detected = false;
    out_.isolated = -1;
    return out_;
  }
  if (fired >= 0 && params_.isolate_largest_exceeding) {
    // Two residuals crossing close together: the channel furthest over the threshold at the
    // detection instant, whether or not its own run is complete yet.
    for (int i = 0; i < kOutputs; ++i) {
      if (out_.run_length[static_cast<std::size_t>(i)] > 0 &&
          std::abs(out_.weighted[i]) > std::abs(out_.weighted[fired])) {
        fired = i;
      }
    }
  }
  out_.fault_detected = fired >= 0;
  out_.isolated = fired;
  return out_;
}

}  // namespace fdisim::diagnosis::sfdi
