// SPDX-License-Identifier: MIT
// Single-input single-output linear models for the MRAC design: state space and transfer
// function (their discretisation is numerics/discretize.h).
#pragma once

#include <Eigen/Dense>

#include "control/mrac/polynomial.h"

namespace fdisim::control::mrac {

/// x' = A x + B u, y = C x + D u with one output and one or more inputs (the columns of B;
/// several only for Gramians and balancing of a redundant group, Eq. 2.68). D is used only for
/// a single input.
struct StateSpace {
  Eigen::MatrixXd A;
  Eigen::MatrixXd B;
  Eigen::RowVectorXd C;
  double D = 0.0;
  int order() const { return static_cast<int>(A.rows()); }
  int inputs() const { return static_cast<int>(B.cols()); }
};

/// G(s) = num(s) / den(s) with den monic.
struct TransferFunction {
  Polynomial num;
  Polynomial den;
  int relative_degree() const { return den.degree() - num.degree(); }
  /// High-frequency gain k_p: the leading coefficient of num (den is monic).
  double high_frequency_gain() const { return num.leading(); }
  std::complex<double> operator()(std::complex<double> s) const { return num(s) / den(s); }
};

/// Characteristic polynomial det(sI - A), monic, by the Faddeev-LeVerrier recursion (exact in
/// exact arithmetic, accurate for the small orders used here).
Polynomial characteristic_polynomial(const Eigen::MatrixXd& A);

/// G(s) = C (sI - A)^-1 B + D. The numerator comes from the determinant lemma
/// det(sI - A + B C) = det(sI - A) (1 + C (sI - A)^-1 B), so num = det(sI-A+BC) - det(sI-A)
/// (+ D det(sI-A)); numerator coefficients below rel_tol * max|coefficient| are dropped from
/// the top so that the relative degree is what the Markov parameters say. With several inputs,
/// `input` picks the column of B (D is then taken as 0).
TransferFunction to_transfer_function(const StateSpace& ss, int input = 0, double rel_tol = 1e-12);

/// Controllable canonical realisation of num/den (den monic, deg num < deg den, or equal with
/// a direct feedthrough D).
StateSpace controllable_canonical(const TransferFunction& tf);

}  // namespace fdisim::control::mrac
