// SPDX-License-Identifier: MIT
#include "diagnosis/smac_fdi/fault_detector.h"

#include <cmath>
#include <stdexcept>

namespace fdisim::diagnosis::smac_fdi {

FaultDetector::FaultDetector(const Params& params) : params_(params) {
  if (!(params_.dt_s > 0.0)) throw std::invalid_argument("FaultDetector.dt_s: expected > 0");
  if (!(params_.gamma2_threshold_radps > 0.0)) {
    throw std::invalid_argument("FaultDetector.gamma2_threshold_radps: expected > 0");
  }
  if (!(params_.arm_s >= 0.0)) throw std::invalid_argument("FaultDetector.arm_s: expected >= 0");
  arm_steps_ = std::llround(params_.arm_s / params_.dt_s);
  for (LowPass& lp : lp1_) lp = LowPass(params_.f1_hz, params_.dt_s, "FaultDetector.f1_hz");
  lp2_ = LowPass(params_.f2_hz, params_.dt_s, "FaultDetector.f2_hz");
}

FaultDetector::Output FaultDetector::step(const Input& in) {
  Output out;
  if (!in.residual_radps.allFinite()) {
    return last_;  // hold on bad data
  }
  for (int i = 0; i < 3; ++i) {
    out.lp1_residual_radps[i] = lp1_[static_cast<std::size_t>(i)].step(in.residual_radps[i]);
  }
  // SMAC-FDI Eq. (5).
  out.gamma1_radps = out.lp1_residual_radps.cwiseAbs().sum();
  out.gamma2_radps = lp2_.step(out.gamma1_radps);
  ++steps_;
  out.fault_detected = steps_ > arm_steps_ && out.gamma2_radps > params_.gamma2_threshold_radps;
  last_ = out;
  return out;
}

}  // namespace fdisim::diagnosis::smac_fdi
