// SPDX-License-Identifier: MIT
#include "diagnosis/sfdi/residual_baseline.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace fdisim::diagnosis::sfdi {

ResidualBaseline::ResidualBaseline(Params params) : params_(std::move(params)) {
  if (!(params_.tau_steps >= 1.0) || !std::isfinite(params_.tau_steps)) {
    throw std::invalid_argument("sfdi.baseline: tau must be at least one observer step");
  }
  if (params_.start_steps < 0) throw std::invalid_argument("sfdi.baseline: start must be >= 0");
  if (!(params_.max_weighted > 0.0 && params_.max_weighted < 1.0)) {
    throw std::invalid_argument("sfdi.baseline_max must be in (0, 1)");
  }
  if (!((params_.L.array() > 0.0).all() && params_.L.allFinite())) {
    throw std::invalid_argument("sfdi.baseline: the weights must be > 0 and finite");
  }
}

OutputVector ResidualBaseline::step(const OutputVector& r, bool frozen) {
  ++steps_;
  if (!frozen && steps_ > params_.start_steps && r.allFinite()) {
    ++samples_;
    const double g = std::max(1.0 / static_cast<double>(samples_), 1.0 / params_.tau_steps);
    b_ += g * (r - b_);
    for (int i = 0; i < kOutputs; ++i) {
      const double limit = params_.max_weighted / params_.L[i];
      b_[i] = std::clamp(b_[i], -limit, limit);
    }
  }
  return r - b_;
}

}  // namespace fdisim::diagnosis::sfdi
