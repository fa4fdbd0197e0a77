// SPDX-License-Identifier: MIT
#include "control/mrac/polynomial.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace fdisim::control::mrac {

Polynomial Polynomial::ascending(std::vector<double> c) { return Polynomial(std::move(c)); }

Polynomial Polynomial::descending(const std::vector<double>& c) {
  return Polynomial(std::vector<double>(c.rbegin(), c.rend()));
}

Polynomial Polynomial::from_real_roots(const std::vector<double>& roots) {
  Polynomial p = constant(1.0);
  for (double r : roots) p = p * ascending({-r, 1.0});
  return p;
}

Polynomial Polynomial::monomial(int power) {
  std::vector<double> c(static_cast<std::size_t>(power) + 1, 0.0);
  c.back() = 1.0;
  return Polynomial(std::move(c));
}

int Polynomial::degree() const {
  for (int i = static_cast<int>(c_.size()) - 1; i >= 0; --i) {
    if (c_[static_cast<std::size_t>(i)] != 0.0) return i;
  }
  return -1;
}

double Polynomial::coeff(int power) const {
  if (power < 0 || power >= static_cast<int>(c_.size())) return 0.0;
  return c_[static_cast<std::size_t>(power)];
}

std::vector<double> Polynomial::descending_coefficients() const {
  const int n = degree();
  std::vector<double> d;
  for (int i = n; i >= 0; --i) d.push_back(coeff(i));
  return d;
}

Polynomial Polynomial::trimmed(double rel_tol) const {
  double max_abs = 0.0;
  for (double v : c_) max_abs = std::max(max_abs, std::abs(v));
  std::vector<double> c = c_;
  while (!c.empty() && std::abs(c.back()) <= rel_tol * max_abs) c.pop_back();
  return Polynomial(std::move(c));
}

Polynomial Polynomial::monic() const {
  const int n = degree();
  std::vector<double> c(static_cast<std::size_t>(n) + 1);
  for (int i = 0; i <= n; ++i) c[static_cast<std::size_t>(i)] = coeff(i) / coeff(n);
  return Polynomial(std::move(c));
}

double Polynomial::operator()(double s) const {
  double v = 0.0;
  for (auto it = c_.rbegin(); it != c_.rend(); ++it) v = v * s + *it;  // Horner
  return v;
}

std::complex<double> Polynomial::operator()(std::complex<double> s) const {
  std::complex<double> v = 0.0;
  for (auto it = c_.rbegin(); it != c_.rend(); ++it) v = v * s + *it;
  return v;
}

Polynomial Polynomial::operator+(const Polynomial& o) const {
  std::vector<double> c(std::max(c_.size(), o.c_.size()), 0.0);
  for (std::size_t i = 0; i < c.size(); ++i) {
    c[i] = coeff(static_cast<int>(i)) + o.coeff(static_cast<int>(i));
  }
  return Polynomial(std::move(c));
}

Polynomial Polynomial::operator-(const Polynomial& o) const { return *this + o * -1.0; }

Polynomial Polynomial::operator*(const Polynomial& o) const {
  if (c_.empty() || o.c_.empty()) return Polynomial();
  std::vector<double> c(c_.size() + o.c_.size() - 1, 0.0);
  for (std::size_t i = 0; i < c_.size(); ++i) {
    for (std::size_t j = 0; j < o.c_.size(); ++j) c[i + j] += c_[i] * o.c_[j];
  }
  return Polynomial(std::move(c));
}

Polynomial Polynomial::operator*(double k) const {
  std::vector<double> c = c_;
  for (double& v : c) v *= k;
  return Polynomial(std::move(c));
}

std::string Polynomial::to_string(int significant_digits) const {
  const int n = degree();
  if (n < 0) return "0";
  std::string out;
  char buf[64];
  for (int i = n; i >= 0; --i) {
    const double v = coeff(i);
    if (v == 0.0 && n > 0) continue;
    const double mag = std::abs(v);
    if (out.empty()) {
      if (v < 0) out += "-";
    } else {
      out += v < 0 ? " - " : " + ";
    }
    const bool unit = mag == 1.0 && i > 0;
    if (!unit) {
      std::snprintf(buf, sizeof buf, "%.*g", significant_digits, mag);
      out += buf;
      if (i > 0) out += " ";
    }
    if (i == 1) out += "s";
    if (i > 1) out += "s^" + std::to_string(i);
  }
  return out;
}

}  // namespace fdisim::control::mrac
