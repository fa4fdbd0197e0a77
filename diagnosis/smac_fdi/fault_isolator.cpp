// SPDX-License-Identifier: MIT
#include "diagnosis/smac_fdi/fault_isolator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace fdisim::diagnosis::smac_fdi {
namespace {

std::int64_t steps_of(double t_s, double dt_s, const char* name, bool allow_zero) {
  if (!(t_s >= 0.0) || !std::isfinite(t_s) || (!allow_zero && t_s == 0.0)) {
    throw std::invalid_argument(std::string("FaultIsolator.") + name +
                                (allow_zero ? ": expected >= 0 s" : ": expected > 0 s"));
  }
  return static_cast<std::int64_t>(std::llround(t_s / dt_s));
}

}  // namespace

FaultIsolator::FaultIsolator(Params params) : params_(std::move(params)) {
  const Params& P = params_;
  if (!(P.dt_s > 0.0)) throw std::invalid_argument("FaultIsolator.dt_s: expected > 0");
  if (!(P.axis_threshold_radps.array() > 0.0).all()) {
    throw std::invalid_argument("FaultIsolator.axis_threshold_radps: expected every entry > 0");
  }
  n_ = static_cast<int>(P.surfaces.size());
  if (n_ < 1 || n_ > model::kMaxSurfaces) {
    throw std::invalid_argument("FaultIsolator.surfaces: expected 1.." +
                                std::to_string(model::kMaxSurfaces) + " surfaces");
  }
  for (int i = 0; i < n_; ++i) {
    const SurfaceSpec& s = P.surfaces[static_cast<std::size_t>(i)];
    const std::string name = "FaultIsolator.surfaces[" + std::to_string(i) + "]";
    if (s.axis < 0 || s.axis > 2) throw std::invalid_argument(name + ".axis: expected 0, 1 or 2");
    if (!(s.lambda_threshold_rad > 0.0)) {
      throw std::invalid_argument(name + ".lambda_threshold_rad: expected > 0");
    }
  }
  settle_steps_ = steps_of(P.settle_s, P.dt_s, "settle_s", true);
  confirm_steps_ = std::max<std::int64_t>(1, steps_of(P.confirm_s, P.dt_s, "confirm_s", true));
  test_steps_ = steps_of(P.test_s, P.dt_s, "test_s", false);
  if (test_steps_ <= settle_steps_) {
    throw std::invalid_argument("FaultIsolator.test_s: expected > settle_s");
  }
  for (int i = 0; i < n_; ++i) {
    const SurfaceSpec& s = P.surfaces[static_cast<std::size_t>(i)];
    const std::string name = "surfaces[" + std::to_string(i) + "].test_s";
    const std::int64_t steps =
        s.test_s == 0.0 ? test_steps_ : steps_of(s.test_s, P.dt_s, name.c_str(), false);
    if (steps <= settle_steps_) {
      throw std::invalid_argument("FaultIsolator." + name + ": expected > settle_s");
    }
    surface_test_steps_.push_back(steps);
  }
  abort_steps_ = std::max<std::int64_t>(1, steps_of(P.abort_s, P.dt_s, "abort_s", true));
  clear_steps_ = std::max<std::int64_t>(1, steps_of(P.clear_s, P.dt_s, "clear_s", true));
  if (!(P.clear_ratio > 0.0 && P.clear_ratio <= 1.0)) {
    throw std::invalid_argument("FaultIsolator.clear_ratio: expected in (0, 1]");
  }
  verdict_test_steps_ = steps_of(P.verdict_test_s, P.dt_s, "verdict_test_s", false);
  response_test_steps_ = steps_of(P.response_test_s, P.dt_s, "response_test_s", false);
  if (P.use_response && response_test_steps_ <= settle_steps_) {
    throw std::invalid_argument("FaultIsolator.response_test_s: expected > settle_s");
  }
  for (double v : {P.response_ratio, P.response_boundary}) {
    if (!(v > 0.0) || !std::isfinite(v)) {
      throw std::invalid_argument("FaultIsolator.response_ratio, response_boundary: expected > 0");
    }
  }
  if (!(P.response_confidence >= 0.0) || !std::isfinite(P.response_confidence)) {
    throw std::invalid_argument("FaultIsolator.response_confidence: expected >= 0");
  }
  if (P.use_response && P.use_verdict) {
    throw std::invalid_argument("FaultIsolator: use_response and use_verdict exclude each other");
  }
  valid_steps_ = steps_of(P.response_valid_s, P.dt_s, "response_valid_s", false);
  clear_quiet_steps_ = std::max<std::int64_t>(
      1, steps_of(P.response_clear_quiet_s, P.dt_s, "response_clear_quiet_s", true));
  for (int i = 0; i < n_; ++i) {
    int size = 0;
    for (int j = 0; j < n_; ++j) {
      size += P.surfaces[static_cast<std::size_t>(j)].axis ==
              P.surfaces[static_cast<std::size_t>(i)].axis;
    }
    group_size_.push_back(size);
  }
  estimated_at_.assign(static_cast<std::size_t>(n_), -1);
  kept_.assign(static_cast<std::size_t>(n_), ResponseTest::Estimate{});
  order_.reserve(static_cast<std::size_t>(n_));
}

void FaultIsolator::clear_verdict(Output& out) {
  mode_ = Mode::idle;
  surface_ = -1;
  position_ = -1;
  out.cleared_now = true;
}

void FaultIsolator::build_order(const Eigen::Vector3d& lp1_residual_radps) {
  // Sec. 3.5: the residual of each axis against its threshold points at a group.
  const Eigen::Vector3d ratio =
      lp1_residual_radps.cwiseAbs().cwiseQuotient(params_.axis_threshold_radps);
  std::array<int, 3> axes{0, 1, 2};
  // Suspected groups (ratio >= 1) first, then by decreasing ratio; ties keep roll, pitch, yaw.
  std::stable_sort(axes.begin(), axes.end(), [&](int a, int b) {
    const bool sa = ratio[a] >= 1.0, sb = ratio[b] >= 1.0;
    if (sa != sb) return sa;
    return ratio[a] > ratio[b];
  });
  order_.clear();
  for (int axis : axes) {
    for (int i = 0; i < n_; ++i) {
      if (params_.surfaces[static_cast<std::size_t>(i)].axis == axis) order_.push_back(i);
    }
  }
}

void FaultIsolator::next_test(const Eigen::Vector3d& lp1_residual_radps) {
  if (position_ + 1 < static_cast<int>(order_.size())) {
    start_test(position_ + 1);
  } else {
    build_order(lp1_residual_radps);
    start_test(0);
  }
}

void FaultIsolator::start_test(int position) {
  position_ = position;
  surface_ = order_[static_cast<std::size_t>(position)];
  in_test_ = 0;
  above_ = 0;
}

bool FaultIsolator::compared(int surface) const {
  return params_.use_response && group_size_[static_cast<std::size_t>(surface)] >= 2;
}

int FaultIsolator::compare_group(int surface) const {
  const int axis = params_.surfaces[static_cast<std::size_t>(surface)].axis;
  const double k = params_.response_confidence;
  int least = -1;
  for (int j = 0; j < n_; ++j) {
    if (params_.surfaces[static_cast<std::size_t>(j)].axis != axis) continue;
    const std::int64_t at = estimated_at_[static_cast<std::size_t>(j)];
    if (at < 0 || step_ - at > valid_steps_) return -1;  // not every surface measured lately
    if (least < 0 ||
        kept_[static_cast<std::size_t>(j)].rho < kept_[static_cast<std::size_t>(least)].rho) {
      least = j;
    }
  }
  const ResponseTest::Estimate& s = kept_[static_cast<std::size_t>(least)];
  const double upper = s.rho + k * s.se;
  if (!(upper < params_.response_boundary)) return -1;
  for (int j = 0; j < n_; ++j) {
    if (j == least || params_.surfaces[static_cast<std::size_t>(j)].axis != axis) continue;
    const ResponseTest::Estimate& p = kept_[static_cast<std::size_t>(j)];
    if (!(upper < params_.response_ratio * (p.rho - k * p.se))) return -1;
  }
  return least;
}

void FaultIsolator::step_response_test(const Input& in, Output& out) {
  if (in_test_ < response_test_steps_) return;
  // The short window: the test's last short_window_s, clear of the transient at its start.
  kept_[static_cast<std::size_t>(surface_)] = in.response.recovery;
  estimated_at_[static_cast<std::size_t>(surface_)] = step_;
  const int failed = compare_group(surface_);
  const bool may_declare = !params_.experimental.declare_needs_alarm || in.fault_detected;
  if (failed >= 0 && may_declare) {
    // The partners' least answer at the declaration: the declared surface is free again when
    // it answers above response_ratio x that.
    double partners = 0.0;
    bool first = true;
    const int axis = params_.surfaces[static_cast<std::size_t>(failed)].axis;
    for (int j = 0; j < n_; ++j) {
      if (j == failed || params_.surfaces[static_cast<std::size_t>(j)].axis != axis) continue;
      const double r = kept_[static_cast<std::size_t>(j)].rho;
      partners = first ? r : std::min(partners, r);
      first = false;
    }
    clear_rho_ = params_.response_ratio * partners;
    surface_ = failed;
    mode_ = Mode::declared;
    recovered_ = 0;
    out.declared_now = true;
    return;
  }
  next_test(in.lp1_residual_radps);
}

FaultIsolator::Output FaultIsolator::step(const Input& in) {
  Output out;
  const bool lambda_ok = in.lambda_rad.size() == n_ && in.lambda_rad.allFinite();
  quiet_ = in.fault_detected ? 0 : quiet_ + 1;
  ++step_;

  switch (mode_) {
    case Mode::idle:
      if (in.fault_detected) {
        build_order(in.lp1_residual_radps);
        mode_ = Mode::testing;
        start_test(0);
      }
      break;

    case Mode::testing: {
      if (quiet_ >= abort_steps_) {
        mode_ = Mode::idle;
        surface_ = -1;
        position_ = -1;
        break;
      }
      ++in_test_;
      if (compared(surface_)) {
        step_response_test(in, out);
        break;
      }
      const bool may_declare = !params_.experimental.declare_needs_alarm || in.fault_detected;
      if (params_.use_verdict) {
        if (in.verdict == LockInHealthEvaluator::Verdict::failed && may_declare) {
          mode_ = Mode::declared;
          recovered_ = 0;
          out.declared_now = true;
        } else if (in.verdict == LockInHealthEvaluator::Verdict::healthy ||
                   in_test_ >= verdict_test_steps_) {
          next_test(in.lp1_residual_radps);
        }
        break;
      }
      const double threshold =
          params_.surfaces[static_cast<std::size_t>(surface_)].lambda_threshold_rad;
      if (lambda_ok && in_test_ > settle_steps_ && in.lambda_rad[surface_] > threshold) {
        ++above_;
      } else {
        above_ = 0;
      }
      // With the response test, a one-surface group's verdict also needs its response low.
      const bool response_low =
          !params_.use_response ||
          (in.response.test.samples > settle_steps_ &&
           in.response.test.rho + params_.response_confidence * in.response.test.se <
               params_.response_single_boundary);
      if (above_ >= confirm_steps_ && may_declare && response_low) {
        mode_ = Mode::declared;
        recovered_ = 0;
        out.declared_now = true;
      } else if (in_test_ >= surface_test_steps_[static_cast<std::size_t>(surface_)]) {
        next_test(in.lp1_residual_radps);
      }
      break;
    }

    case Mode::declared: {
      if (params_.use_response) {
        // Free again when it answers the excitation: as its partners did at the declaration
        // (a compared group), or above the one-surface boundary.
        const ResponseTest::Estimate& r = in.response.recovery;
        const double level = compared(surface_) ? clear_rho_ : params_.response_single_boundary;
        const bool answers =
            r.samples > settle_steps_ && r.rho - params_.response_confidence * r.se > level;
        recovered_ = answers ? recovered_ + 1 : 0;
        if (quiet_ >= clear_quiet_steps_ || recovered_ >= clear_steps_) clear_verdict(out);
        break;
      }
      const double clear_level =
          params_.clear_ratio *
          params_.surfaces[static_cast<std::size_t>(surface_)].lambda_threshold_rad;
      const bool recovered =
          params_.use_verdict
              ? in.verdict == LockInHealthEvaluator::Verdict::healthy
              : params_.clear_on_lambda && lambda_ok && in.lambda_rad[surface_] < clear_level;
      recovered_ = recovered ? recovered_ + 1 : 0;
      if (quiet_ >= clear_steps_ || recovered_ >= clear_steps_) clear_verdict(out);
      break;
    }
  }

  out.mode = mode_;
  out.surface_under_test = mode_ == Mode::idle ? -1 : surface_;
  out.isolated_surface = mode_ == Mode::declared ? surface_ : -1;
  return out;
}

}  // namespace fdisim::diagnosis::smac_fdi
