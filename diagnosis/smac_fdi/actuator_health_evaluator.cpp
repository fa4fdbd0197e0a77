// SPDX-License-Identifier: MIT
#include "diagnosis/smac_fdi/actuator_health_evaluator.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace fdisim::diagnosis::smac_fdi {

ActuatorHealthEvaluator::ActuatorHealthEvaluator(Params params) : params_(std::move(params)) {
  if (!(params_.dt_s > 0.0)) {
    throw std::invalid_argument("ActuatorHealthEvaluator.dt_s: expected > 0");
  }
  n_ = static_cast<int>(params_.channels.size());
  if (n_ < 1 || n_ > model::kMaxSurfaces) {
    throw std::invalid_argument("ActuatorHealthEvaluator.channels: expected 1.." +
                                std::to_string(model::kMaxSurfaces) + " channels");
  }
  for (int i = 0; i < n_; ++i) {
    Channel& c = params_.channels[static_cast<std::size_t>(i)];
    const std::string name = "ActuatorHealthEvaluator.channels[" + std::to_string(i) + "]";
    if (c.lambda_steps < 1 || c.lambda_steps > kMaxLambda) {
      throw std::invalid_argument(name + ".lambda_steps: expected 1.." +
                                  std::to_string(kMaxLambda));
    }
    if (c.weights.size() == 0) {
      c.weights = model::SurfaceVector::Zero(n_);
      c.weights[i] = 1.0;
    }
    if (c.weights.size() != n_ || !c.weights.allFinite()) {
      throw std::invalid_argument(name + ".weights: expected " + std::to_string(n_) +
                                  " finite values");
    }
    lp1_.emplace_back(params_.f1_hz, params_.dt_s, "ActuatorHealthEvaluator.f1_hz");
    if (!(c.f3_hz >= 0.0) || !std::isfinite(c.f3_hz)) {
      throw std::invalid_argument(name + ".f3_hz: expected a finite value >= 0 (0: f3_hz)");
    }
    lp3_.emplace_back(
        c.f3_hz > 0.0 ? c.f3_hz : params_.f3_hz, params_.dt_s,
        c.f3_hz > 0.0 ? "ActuatorHealthEvaluator.channels.f3_hz" : "ActuatorHealthEvaluator.f3_hz");
    lp3_cos_.push_back(lp3_.back());
    coherent_ = coherent_ || c.detector == Detector::coherent;
  }
  history_.assign(kMaxLambda + 1, model::SurfaceVector::Zero(n_));
  mean_ = model::SurfaceVector::Zero(n_);
}

ActuatorHealthEvaluator::Output ActuatorHealthEvaluator::step(const Input& in) {
  Output out;
  out.lambda_rad = model::SurfaceVector::Zero(n_);
  const bool references_ok =
      !coherent_ || (in.reference_sin.size() == n_ && in.reference_cos.size() == n_ &&
                     in.reference_sin.allFinite() && in.reference_cos.allFinite());
  const bool ok = in.command_rad.size() == n_ && in.excitation_rad.size() == n_ &&
                  in.command_rad.allFinite() && in.excitation_rad.allFinite() && references_ok;
  if (!ok) {  // hold on bad data
    for (int i = 0; i < n_; ++i) out.lambda_rad[i] = lambda_of(i);
    return out;
  }
  head_ = (head_ + 1) % (kMaxLambda + 1);
  history_[static_cast<std::size_t>(head_)] = in.excitation_rad;
  for (int i = 0; i < n_; ++i) {
    const auto si = static_cast<std::size_t>(i);
    const Channel& c = params_.channels[si];
    const double watched = c.weights.dot(in.command_rad);
    // The mean tracker starts at the first sample, not at zero: trim deflections are not zero.
    if (!seeded_) lp1_[si].reset(watched);
    mean_[i] = lp1_[si].step(watched);
    const int slot = (head_ - c.lambda_steps + 2 * (kMaxLambda + 1)) % (kMaxLambda + 1);
    const double delayed = history_[static_cast<std::size_t>(slot)][i];
    const double x = delayed + (watched - mean_[i]);
    if (c.detector == Detector::rectified) {
      out.lambda_rad[i] = lp3_[si].step(std::abs(x));  // SMAC-FDI Eq. (17)
    } else {
      lp3_[si].step(x * in.reference_sin[i]);
      lp3_cos_[si].step(x * in.reference_cos[i]);
      out.lambda_rad[i] = lambda_of(i);
    }
  }
  seeded_ = true;
  return out;
}

double ActuatorHealthEvaluator::lambda_of(int i) const {
  const auto si = static_cast<std::size_t>(i);
  if (params_.channels[si].detector == Detector::rectified) return lp3_[si].value();
  // x = a sin(phase + phi) gives LP(x sin) -> (a/2) cos phi, LP(x cos) -> (a/2) sin phi:
  // a = 2 |(LP(x sin), LP(x cos))|, reported as Eq. (17)'s mean |a sin| = 2a/pi.
  constexpr double kTwoOverPi = 2.0 / 3.14159265358979323846;
  return kTwoOverPi * 2.0 * std::hypot(lp3_[si].value(), lp3_cos_[si].value());
}

}  // namespace fdisim::diagnosis::smac_fdi
