// SPDX-License-Identifier: MIT
#include "diagnosis/mmae/declaration.h"

#include <sstream>
#include <stdexcept>

namespace fdisim::diagnosis {

void validate(const DeclarationParams& params) {
  std::ostringstream msg;
  if (!(params.detect_threshold > 0.0 && params.detect_threshold < 1.0)) {
    msg << "DeclarationParams: detect_threshold: expected in (0, 1), found "
        << params.detect_threshold;
  } else if (!(params.isolate_threshold >= 0.5 && params.isolate_threshold < 1.0)) {
    msg << "DeclarationParams: isolate_threshold: expected in [0.5, 1), found "
        << params.isolate_threshold;
  } else if (params.dwell_steps < 1) {
    msg << "DeclarationParams: dwell_steps: expected >= 1, found " << params.dwell_steps;
  } else if (params.release_dwell_steps < 1) {
    msg << "DeclarationParams: release_dwell_steps: expected >= 1, found "
        << params.release_dwell_steps;
  } else {
    return;
  }
  throw std::invalid_argument(msg.str());
}

Declaration::Declaration(DeclarationParams params, int nf) : params_(params), nf_(nf) {
  validate(params_);
  if (nf_ < 0) throw std::invalid_argument("Declaration: nf: expected >= 0");
}

void Declaration::step(const Eigen::VectorXd& p) {
  int best = -1;
  for (Eigen::Index k = 0; k < p.size(); ++k) {
    if (k == nf_) continue;
    if (best < 0 || p(k) > p(best)) best = static_cast<int>(k);
  }
  if (best >= 0 && p(best) > params_.isolate_threshold) {
    run_ = best == candidate_ ? run_ + 1 : 1;
    candidate_ = best;
  } else {
    run_ = 0;
    candidate_ = -1;
  }
  detect_run_ = 1.0 - p(nf_) > params_.detect_threshold ? detect_run_ + 1 : 0;
  nf_run_ = p(nf_) > params_.isolate_threshold ? nf_run_ + 1 : 0;
  if (!params_.hold) return;
  if (run_ >= params_.dwell_steps) {
    held_ = candidate_;  // declared, or replaced by another declaration
  } else if (nf_run_ >= params_.release_dwell_steps) {
    held_ = -1;  // no failure confirmed: released
  }
}

void Declaration::reset(int declared) {
  candidate_ = declared;
  run_ = declared >= 0 ? params_.dwell_steps : 0;
  detect_run_ = declared >= 0 ? params_.dwell_steps : 0;
  nf_run_ = 0;
  held_ = params_.hold ? declared : -1;
}

}  // namespace fdisim::diagnosis
