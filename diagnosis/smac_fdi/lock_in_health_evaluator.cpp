// SPDX-License-Identifier: MIT
#include "diagnosis/smac_fdi/lock_in_health_evaluator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace fdisim::diagnosis::smac_fdi {
namespace {

constexpr double kTwoPi = 2.0 * 3.14159265358979323846;

// Removes the least-squares line a + b m from x (a stuck surface adds a bias and a slow drift
// to e; over a whole period the demodulation rejects a constant exactly but not a ramp), then
// demodulates: (2/P) sum x_m ref_m.
std::complex<double> demodulate(std::vector<double>& x,
                                const std::vector<std::complex<double>>& ref) {
  const int n = static_cast<int>(x.size());
  double sm = 0.0, sx = 0.0, smm = 0.0, smx = 0.0;
  for (int m = 0; m < n; ++m) {
    const double xm = x[static_cast<std::size_t>(m)];
    sm += m;
    sx += xm;
    smm += static_cast<double>(m) * m;
    smx += m * xm;
  }
  const double den = n * smm - sm * sm;
  const double b = den != 0.0 ? (n * smx - sm * sx) / den : 0.0;
  const double a = (sx - b * sm) / n;
  std::complex<double> z(0.0, 0.0);
  for (int m = 0; m < n; ++m) {
    z += (x[static_cast<std::size_t>(m)] - a - b * m) * ref[static_cast<std::size_t>(m)];
  }
  return z * (2.0 / n);
}

}  // namespace

LockInHealthEvaluator::LockInHealthEvaluator(Params params) : params_(params) {
  const Params& P = params_;
  if (!(P.dt_s > 0.0) || !std::isfinite(P.dt_s)) {
    throw std::invalid_argument("LockInHealthEvaluator.dt_s: expected > 0");
  }
  if (!(P.omega_radps > 0.0) || !std::isfinite(P.omega_radps)) {
    throw std::invalid_argument("LockInHealthEvaluator.omega_radps: expected > 0");
  }
  const double steps = kTwoPi / (P.omega_radps * P.dt_s);
  period_ = static_cast<int>(std::llround(steps));
  if (period_ < 4 || period_ > kMaxPeriodSteps || std::abs(steps - period_) > 1e-6 * steps) {
    throw std::invalid_argument(
        "LockInHealthEvaluator.omega_radps: expected a period of a whole number (4.." +
        std::to_string(kMaxPeriodSteps) + ") of steps dt_s");
  }
  if (!(P.settle_s >= 0.0) || !std::isfinite(P.settle_s)) {
    throw std::invalid_argument("LockInHealthEvaluator.settle_s: expected >= 0 s");
  }
  settle_steps_ = static_cast<std::int64_t>(std::llround(P.settle_s / P.dt_s));
  if (P.min_blocks < 2) {
    throw std::invalid_argument("LockInHealthEvaluator.min_blocks: expected >= 2");
  }
  if (P.max_blocks < P.min_blocks) {
    throw std::invalid_argument("LockInHealthEvaluator.max_blocks: expected >= min_blocks");
  }
  if (!(P.failed_fraction > 0.0 && P.failed_fraction < 1.0)) {
    throw std::invalid_argument("LockInHealthEvaluator.failed_fraction: expected in (0, 1)");
  }
  if (!(P.z > 0.0) || !std::isfinite(P.z)) {
    throw std::invalid_argument("LockInHealthEvaluator.z: expected > 0");
  }
  for (int m = 0; m < period_; ++m) {
    ref_.push_back(std::polar(1.0, -P.omega_radps * P.dt_s * m));
  }
  e_.reserve(static_cast<std::size_t>(period_));
  r_.reserve(static_cast<std::size_t>(period_));
  rp_.reserve(static_cast<std::size_t>(period_));
  E_.assign(static_cast<std::size_t>(P.max_blocks), {0.0, 0.0});
  B_.assign(static_cast<std::size_t>(P.max_blocks), {0.0, 0.0});
  Bp_.assign(static_cast<std::size_t>(P.max_blocks), {0.0, 0.0});
}

void LockInHealthEvaluator::finish_block() {
  const auto slot = static_cast<std::size_t>(ring_head_);
  E_[slot] = demodulate(e_, ref_);
  B_[slot] = demodulate(r_, ref_);
  Bp_[slot] = has_partner_ ? demodulate(rp_, ref_) : std::complex<double>(0.0, 0.0);
  e_.clear();
  r_.clear();
  rp_.clear();
  ring_head_ = (ring_head_ + 1) % params_.max_blocks;
  if (ring_count_ < params_.max_blocks) ++ring_count_;
  estimate();
}

bool LockInHealthEvaluator::solve(int skip, double& phi, double& phi_p) const {
  std::complex<double> E(0.0, 0.0), B(0.0, 0.0), Bp(0.0, 0.0);
  for (int m = 0; m < ring_count_; ++m) {
    if (m == skip) continue;
    const auto i = static_cast<std::size_t>(m);
    E += E_[i];
    B += B_[i];
    Bp += Bp_[i];
  }
  // Scale-free: sums, not means (the same factor on both sides).
  if (!has_partner_) {
    // -E = phi B in the least-squares sense over its real and imaginary parts.
    const double den = std::norm(B);
    if (!(den > 0.0)) return false;
    phi = -std::real(E * std::conj(B)) / den;
    phi_p = 0.0;
    return true;
  }
  // Least squares over the real and imaginary parts, -E = phi B + phi_p Bp, with phi_p
  // shrunk towards 0 by partner_ridge |B|^2: when the tested surface is stuck the loop does
  // not react, Bp ~ 0 and only phi is determined (an exact 2x2 solve then amplifies noise).
  const double bb = std::norm(B), pp = std::norm(Bp), bp = std::real(B * std::conj(Bp));
  const double be = std::real(B * std::conj(E)), pe = std::real(Bp * std::conj(E));
  const double a11 = bb, a12 = bp, a22 = pp + params_.partner_ridge * bb;
  const double det = a11 * a22 - a12 * a12;
  if (!(bb > 0.0) || !(det > 1e-12 * a11 * a22)) return false;
  phi = -(a22 * be - a12 * pe) / det;
  phi_p = -(a11 * pe - a12 * be) / det;
  return true;
}

void LockInHealthEvaluator::estimate() {
  Output& o = last_;
  o.blocks = ring_count_;
  o.verdict = Verdict::undecided;
  double phi = 0.0, phi_p = 0.0;
  if (!solve(-1, phi, phi_p)) {  // the regressors say nothing here: nothing to decide
    o.missing_fraction = o.partner_missing_fraction = o.sigma = 0.0;
    return;
  }
  o.missing_fraction = phi;
  o.partner_missing_fraction = phi_p;
  const int M = ring_count_;
  if (M < 2) {
    o.sigma = 0.0;
    return;
  }
  // Jackknife over the blocks.
  double sum = 0.0, sum2 = 0.0;
  for (int m = 0; m < M; ++m) {
    double a = 0.0, b = 0.0;
    if (!solve(m, a, b)) {
      o.sigma = 0.0;
      return;
    }
    sum += a;
    sum2 += a * a;
  }
  const double mean = sum / M;
  const double var = static_cast<double>(M - 1) / M * std::max(0.0, sum2 - M * mean * mean);
  const int dof = M - 1;
  // Student-t widening of the estimated spread (few blocks, the variance itself estimated).
  const double widen = dof > 2 ? std::sqrt(static_cast<double>(dof) / (dof - 2)) : 2.0;
  o.sigma = std::sqrt(var) * widen;
  if (M >= params_.min_blocks) {
    const double margin = params_.z * o.sigma;
    if (phi - margin > params_.failed_fraction) o.verdict = Verdict::failed;
    if (phi + margin < params_.failed_fraction) o.verdict = Verdict::healthy;
  }
}

LockInHealthEvaluator::Output LockInHealthEvaluator::step(const Input& in) {
  if (in.surface != surface_) {
    surface_ = in.surface;
    in_test_ = 0;
    e_.clear();
    r_.clear();
    rp_.clear();
    ring_head_ = ring_count_ = 0;
    has_partner_ = in.has_partner;
    last_ = Output{};
  }
  last_.surface = surface_;
  if (surface_ < 0) return last_;
  const bool ok = std::isfinite(in.response) && std::isfinite(in.regressor);
  // A bad sample breaks the block's time base: drop the block in progress.
  if (!ok || !std::isfinite(in.partner_regressor)) {
    e_.clear();
    r_.clear();
    rp_.clear();
    return last_;
  }
  if (in_test_++ < settle_steps_) return last_;
  e_.push_back(in.response);
  r_.push_back(in.regressor);
  rp_.push_back(in.partner_regressor);
  if (static_cast<int>(e_.size()) == period_) finish_block();
  return last_;
}

LockInHealthEvaluator::Input lock_in_sample(const TurnRateModel& model, double dt_s, int surface,
                                            int axis, const std::vector<int>& partners,
                                            const Eigen::Vector3d& previous_gyro_radps,
                                            const AirInput& previous_air,
                                            const model::SurfaceVector& previous_u_rad,
                                            const Eigen::Vector3d& gyro_radps) {
  LockInHealthEvaluator::Input li;
  li.surface = surface;
  const Eigen::Vector3d f = model.omega_dot(previous_gyro_radps, previous_air, previous_u_rad);
  model::SurfaceVector without = previous_u_rad;
  without[surface] = 0.0;
  const Eigen::Vector3d f0 = model.omega_dot(previous_gyro_radps, previous_air, without);
  li.response = gyro_radps[axis] - previous_gyro_radps[axis] - dt_s * f[axis];
  li.regressor = dt_s * (f[axis] - f0[axis]);
  li.has_partner = !partners.empty();
  if (li.has_partner) {
    without = previous_u_rad;
    for (int j : partners) without[j] = 0.0;
    const Eigen::Vector3d fp = model.omega_dot(previous_gyro_radps, previous_air, without);
    li.partner_regressor = dt_s * (f[axis] - fp[axis]);
  }
  return li;
}

}  // namespace fdisim::diagnosis::smac_fdi
