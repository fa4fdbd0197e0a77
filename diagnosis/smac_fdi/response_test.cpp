// SPDX-License-Identifier: MIT
#include "diagnosis/smac_fdi/response_test.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>

namespace fdisim::diagnosis::smac_fdi {
namespace {

// |1 - LP(e^{j omega dt})| of the first-order low-pass y_k = y_{k-1} + a (x_k - y_{k-1})
// (numerics/low_pass.h): LP(z) = a / (1 - (1 - a) z^-1). Derived; tested.
double highpass_gain(double alpha, double omega_radps, double dt_s) {
  const std::complex<double> z_inv = std::polar(1.0, -omega_radps * dt_s);
  return std::abs(1.0 - alpha / (1.0 - (1.0 - alpha) * z_inv));
}

}  // namespace

ResponseTest::ResponseTest(const Params& params) : params_(params) {
  const Params& P = params_;
  if (!(P.dt_s > 0.0) || !std::isfinite(P.dt_s)) {
    throw std::invalid_argument("ResponseTest.dt_s: expected > 0");
  }
  if (!(P.highpass_hz > 0.0) || !std::isfinite(P.highpass_hz)) {
    throw std::invalid_argument("ResponseTest.highpass_hz: expected > 0");
  }
  if (!(P.window_s > 0.0) || !std::isfinite(P.window_s)) {
    throw std::invalid_argument("ResponseTest.window_s: expected > 0");
  }
  if (!(P.short_window_s > 0.0) || P.short_window_s > P.window_s) {
    throw std::invalid_argument("ResponseTest.short_window_s: expected in (0, window_s]");
  }
  long_n_ = std::max(1, static_cast<int>(std::lround(P.window_s / P.dt_s)));
  short_n_ = std::max(1, static_cast<int>(std::lround(P.short_window_s / P.dt_s)));
  if (long_n_ > 100000) throw std::invalid_argument("ResponseTest.window_s: at most 1e5 steps");
  ring_.assign(static_cast<std::size_t>(long_n_), Sample{});
  hp_alpha_ = 1.0 - std::exp(-2.0 * 3.14159265358979323846 * P.highpass_hz * P.dt_s);
}

void ResponseTest::restart() {
  count_ = 0;
  head_ = 0;
  long_sum_ = Sample{};
  short_sum_ = Sample{};
}

ResponseTest::Estimate ResponseTest::estimate(const Sample& sum, int n, double omega) const {
  Estimate e;
  e.samples = n;
  if (n < 2 || !(sum.e > 0.0)) return e;
  const double inv_n = 1.0 / n;
  const double gain = highpass_gain(hp_alpha_, omega, params_.dt_s);
  // x = a sin(phase + phi): mean(x sin) = (a/2) cos phi, mean(x cos) = (a/2) sin phi.
  const double ms = sum.s * inv_n, mc = sum.c * inv_n;
  const double a = 2.0 * std::hypot(ms, mc) / gain;
  const double expected = sum.e * inv_n;
  // The window's spread without its coherent part; each component estimate has sd
  // sigma sqrt(2/N) for white noise of sd sigma (derived; tested).
  const double var = std::max(0.0, sum.xx * inv_n - 2.0 * (ms * ms + mc * mc));
  e.rho = a / expected;
  e.se = std::sqrt(var * 2.0 * inv_n) / gain / expected;
  return e;
}

ResponseTest::Output ResponseTest::step(const Input& in) {
  Output out;
  const bool ok = in.rates_radps.allFinite() && std::isfinite(in.phase_rad) &&
                  std::isfinite(in.expected_radps) && in.axis >= 0 && in.axis <= 2;
  if (ok) {
    if (!seeded_) {
      mean_ = in.rates_radps;
      seeded_ = true;
    }
    mean_ += hp_alpha_ * (in.rates_radps - mean_);
  }
  if (!in.active || !ok || !(in.omega_radps > 0.0) || !(in.expected_radps > 0.0)) {
    if (!in.active) restart();
    return out;
  }
  const double x = in.rates_radps[in.axis] - mean_[in.axis];
  const Sample s{x * std::sin(in.phase_rad), x * std::cos(in.phase_rad), x * x, in.expected_radps};
  auto add = [](Sample& a, const Sample& b, double sign) {
    a.s += sign * b.s;
    a.c += sign * b.c;
    a.xx += sign * b.xx;
    a.e += sign * b.e;
  };
  // The ring holds the last long_n_ samples; head_ is the next slot.
  if (count_ >= long_n_) add(long_sum_, ring_[static_cast<std::size_t>(head_)], -1.0);
  if (count_ >= short_n_) {
    const int old = (head_ - short_n_ + long_n_) % long_n_;
    add(short_sum_, ring_[static_cast<std::size_t>(old)], -1.0);
  }
  ring_[static_cast<std::size_t>(head_)] = s;
  add(long_sum_, s, 1.0);
  add(short_sum_, s, 1.0);
  head_ = (head_ + 1) % long_n_;
  ++count_;
  out.test = estimate(long_sum_, std::min(count_, long_n_), in.omega_radps);
  out.recovery = estimate(short_sum_, std::min(count_, short_n_), in.omega_radps);
  return out;
}

}  // namespace fdisim::diagnosis::smac_fdi
