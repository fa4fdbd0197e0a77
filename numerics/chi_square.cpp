// SPDX-License-Identifier: MIT
#include "numerics/chi_square.h"

#include <cmath>
#include <stdexcept>

namespace fdisim::numerics {
namespace {

constexpr int kMaxIterations = 1000;
constexpr double kEps = 1e-15;

// P(a, x) by its series, for x < a + 1.
double lower_series(double a, double x) {
  double term = 1.0 / a, sum = term;
  for (int n = 1; n < kMaxIterations; ++n) {
    term *= x / (a + n);
    sum += term;
    if (std::abs(term) < std::abs(sum) * kEps) break;
  }
  return sum * std::exp(-x + a * std::log(x) - std::lgamma(a));
}

// Q(a, x) by its continued fraction (modified Lentz), for x >= a + 1.
double upper_fraction(double a, double x) {
  constexpr double kTiny = 1e-300;
  double b = x + 1.0 - a, c = 1.0 / kTiny, d = 1.0 / b, h = d;
  for (int i = 1; i < kMaxIterations; ++i) {
    const double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    if (std::abs(d) < kTiny) d = kTiny;
    c = b + an / c;
    if (std::abs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1.0) < kEps) break;
  }
  return std::exp(-x + a * std::log(x) - std::lgamma(a)) * h;
}

}  // namespace

double chi_square_upper_tail(double dof, double x) {
  if (!(dof > 0.0)) throw std::invalid_argument("chi_square_upper_tail: dof: expected > 0");
  if (x <= 0.0) return 1.0;
  const double a = 0.5 * dof, hx = 0.5 * x;
  return hx < a + 1.0 ? 1.0 - lower_series(a, hx) : upper_fraction(a, hx);
}

double chi_square_quantile_upper(double dof, double tail) {
  if (!(tail > 0.0 && tail < 1.0)) {
    throw std::invalid_argument("chi_square_quantile_upper: tail: expected in (0, 1)");
  }
  double lo = 0.0, hi = dof + 10.0;
  while (chi_square_upper_tail(dof, hi) > tail) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-12 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (chi_square_upper_tail(dof, mid) > tail ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace fdisim::numerics
