// SPDX-License-Identifier: MIT
#include "diagnosis/smac_fdi/fault_detector.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fdisim::diagnosis::smac_fdi {

using numerics::LowPass;

FaultDetector::FaultDetector(const Params& params) : params_(params) {
  if (!(params_.dt_s > 0.0)) throw std::invalid_argument("FaultDetector.dt_s: expected > 0");
  if (!(params_.gamma2_threshold_radps > 0.0)) {
    throw std::invalid_argument("FaultDetector.gamma2_threshold_radps: expected > 0");
  }
  if (!(params_.arm_s >= 0.0)) throw std::invalid_argument("FaultDetector.arm_s: expected >= 0");
  if (!(params_.experimental.adaptive_gain >= 0.0)) {
    throw std::invalid_argument("FaultDetector.experimental.adaptive_gain: expected >= 0");
  }
  if (!(params_.norm_threshold > 0.0)) {
    throw std::invalid_argument("FaultDetector.norm_threshold: expected > 0");
  }
  if (!(params_.norm_floor_radps > 0.0)) {
    throw std::invalid_argument("FaultDetector.norm_floor_radps: expected > 0");
  }
  if (!(params_.norm_learn_below > 0.0 && params_.norm_learn_below <= 1.0)) {
    throw std::invalid_argument("FaultDetector.norm_learn_below: expected in (0, 1]");
  }
  if (!(params_.release_fraction > 0.0 && params_.release_fraction <= 1.0)) {
    throw std::invalid_argument("FaultDetector.release_fraction: expected in (0, 1]");
  }
  if (!(params_.norm_average_s >= 0.0)) {
    throw std::invalid_argument("FaultDetector.norm_average_s: expected >= 0 (0: no limit)");
  }
  average_steps_ = std::llround(params_.norm_average_s / params_.dt_s);
  if (!(params_.norm_learn_hz > 0.0) || !(params_.norm_clip > 0.0)) {
    throw std::invalid_argument("FaultDetector.norm_learn_hz, norm_clip: expected > 0");
  }
  learn_gain_ =
      1.0 - std::exp(-2.0 * 3.14159265358979323846 * params_.norm_learn_hz * params_.dt_s);
  level_ = LowPass(params_.experimental.adaptive_f_hz, params_.dt_s,
                   "FaultDetector.experimental.adaptive_f_hz");
  threshold_radps_ = params_.normalized ? params_.norm_threshold : params_.gamma2_threshold_radps;
  var_.setConstant(params_.norm_floor_radps * params_.norm_floor_radps);
  arm_steps_ = std::llround(params_.arm_s / params_.dt_s);
  for (LowPass& lp : lp1_) lp = LowPass(params_.f1_hz, params_.dt_s, "FaultDetector.f1_hz");
  lp2_ = LowPass(params_.f2_hz, params_.dt_s, "FaultDetector.f2_hz");
}

Eigen::Vector3d FaultDetector::spread_radps() const {
  Eigen::Vector3d s;
  for (int i = 0; i < 3; ++i) {
    s[i] = std::max(params_.norm_floor_radps, std::sqrt(var_[i]));
  }
  return s;
}

FaultDetector::Output FaultDetector::step(const Input& in) {
  Output out;
  if (!in.residual_radps.allFinite()) {
    return last_;  // hold on bad data
  }
  for (int i = 0; i < 3; ++i) {
    out.lp1_residual_radps[i] = lp1_[static_cast<std::size_t>(i)].step(in.residual_radps[i]);
  }
  if (params_.normalized) {
    // Eq. (5) with each axis in units of its own fault-free spread (see Params::normalized).
    const Eigen::Vector3d s = spread_radps();
    out.gamma1_radps = out.lp1_residual_radps.cwiseAbs().cwiseQuotient(s).sum();
  } else {
    // SMAC-FDI Eq. (5).
    out.gamma1_radps = out.lp1_residual_radps.cwiseAbs().sum();
  }
  out.gamma2_radps = lp2_.step(out.gamma1_radps);
  ++steps_;
  out.threshold_radps = threshold_radps_;
  // Raised above the threshold; held (release_fraction < 1) until under the release level.
  const bool held =
      last_.fault_detected && out.gamma2_radps > params_.release_fraction * threshold_radps_;
  out.fault_detected = steps_ > arm_steps_ && (out.gamma2_radps > threshold_radps_ || held);
  if (params_.normalized && !out.fault_detected &&
      (steps_ <= arm_steps_ || out.gamma2_radps < params_.norm_learn_below * threshold_radps_)) {
    const Eigen::Vector3d s = spread_radps();
    ++learned_;
    // Plain average at first; with norm_average_s only over that start (see Params).
    const bool plain = average_steps_ == 0 || steps_ <= average_steps_ || learned_ == 1;
    const double w =
        plain ? std::max(learn_gain_, 1.0 / static_cast<double>(learned_)) : learn_gain_;
    for (int i = 0; i < 3; ++i) {
      const double y = out.lp1_residual_radps[i];
      const double c = params_.norm_clip * s[i];
      // The first sample is taken whole (w = 1): the floor is not a measurement.
      var_[i] += w * (std::min(y * y, learned_ == 1 ? y * y : c * c) - var_[i]);
    }
  }
  if (params_.experimental.adaptive_gain > 0.0 && !out.fault_detected) {
    // Remark 1: Eq. (12)'s lower bound on-line. The level learns from the first step (while
    // armed it learns the flight condition it starts in) and is frozen while a fault is
    // flagged, so that the fault's own residual does not raise the threshold that detects it.
    if (steps_ == 1) level_.reset(out.gamma2_radps);
    const double level = level_.step(out.gamma2_radps);
    const double floor =
        params_.normalized ? params_.norm_threshold : params_.gamma2_threshold_radps;
    threshold_radps_ = std::max(floor, params_.experimental.adaptive_gain * level);
  }
  last_ = out;
  return out;
}

}  // namespace fdisim::diagnosis::smac_fdi
