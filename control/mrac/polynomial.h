// SPDX-License-Identifier: MIT
// Real polynomials in s for the MRAC design (Rupp ch. 2): products, sums, evaluation.
#pragma once

#include <complex>
#include <string>
#include <vector>

namespace fdisim::control::mrac {

/// A real polynomial c_0 + c_1 s + ... + c_n s^n. Coefficients are stored in ascending powers
/// (index = power); the constructors taking "descending" lists follow the MATLAB convention.
class Polynomial {
 public:
  Polynomial() = default;
  /// From ascending coefficients {c_0, c_1, ...}.
  static Polynomial ascending(std::vector<double> c);
  /// From descending coefficients {c_n, ..., c_0} (as MATLAB's `tf` and the thesis print them).
  static Polynomial descending(const std::vector<double>& c);
  /// Monic polynomial with the given real roots: prod (s - root_i).
  static Polynomial from_real_roots(const std::vector<double>& roots);
  static Polynomial constant(double c) { return ascending({c}); }
  /// s^power.
  static Polynomial monomial(int power);

  /// Degree after dropping exactly-zero leading coefficients; -1 for the zero polynomial.
  int degree() const;
  /// Coefficient of s^power (0 beyond the stored length).
  double coeff(int power) const;
  double leading() const { return coeff(degree()); }
  const std::vector<double>& coefficients() const { return c_; }
  /// Descending coefficients {c_n, ..., c_0}.
  std::vector<double> descending_coefficients() const;

  /// Drops leading coefficients with |c| <= rel_tol * max|c| (numerical noise of a
  /// state-space to transfer-function conversion).
  Polynomial trimmed(double rel_tol) const;
  /// Divided by the leading coefficient.
  Polynomial monic() const;

  double operator()(double s) const;
  std::complex<double> operator()(std::complex<double> s) const;

  Polynomial operator+(const Polynomial& o) const;
  Polynomial operator-(const Polynomial& o) const;
  Polynomial operator*(const Polynomial& o) const;
  Polynomial operator*(double k) const;

  /// E.g. "153 s^2 + 2468 s + 360.1".
  std::string to_string(int significant_digits = 6) const;

 private:
  explicit Polynomial(std::vector<double> c) : c_(std::move(c)) {}
  std::vector<double> c_;  // ascending powers
};

}  // namespace fdisim::control::mrac
