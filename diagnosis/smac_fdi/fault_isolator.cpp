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
  order_.reserve(static_cast<std::size_t>(n_));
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

FaultIsolator::Output FaultIsolator::step(const Input& in) {
  Output out;
  const bool lambda_ok = in.lambda_rad.size() == n_ && in.lambda_rad.allFinite();
  quiet_ = in.fault_detected ? 0 : quiet_ + 1;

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
      if (above_ >= confirm_steps_ && may_declare) {
        mode_ = Mode::declared;
        recovered_ = 0;
        out.declared_now = true;
      } else if (in_test_ >= surface_test_steps_[static_cast<std::size_t>(surface_)]) {
        next_test(in.lp1_residual_radps);
      }
      break;
    }

    case Mode::declared: {
      const double clear_level =
          params_.clear_ratio *
          params_.surfaces[static_cast<std::size_t>(surface_)].lambda_threshold_rad;
      const bool recovered =
          params_.use_verdict
              ? in.verdict == LockInHealthEvaluator::Verdict::healthy
              : params_.clear_on_lambda && lambda_ok && in.lambda_rad[surface_] < clear_level;
      recovered_ = recovered ? recovered_ + 1 : 0;
      if (quiet_ >= clear_steps_ || recovered_ >= clear_steps_) {
        mode_ = Mode::idle;
        surface_ = -1;
        position_ = -1;
        out.cleared_now = true;
      }
      break;
    }
  }

  out.mode = mode_;
  out.surface_under_test = mode_ == Mode::idle ? -1 : surface_;
  out.isolated_surface = mode_ == Mode::declared ? surface_ : -1;
  return out;
}

}  // namespace fdisim::diagnosis::smac_fdi
