// SPDX-License-Identifier: MIT
// Model-reference matching parameters of the output-feedback MRAC, Rupp Eq. 2.29 (existence:
// Appendix A.1, a Bezout identity).
#pragma once

#include <Eigen/Dense>

#include "control/mrac/state_space.h"

namespace fdisim::control::mrac {

/// The design problem: plant G(s) = k_p Z_a(s)/P(s) of the healthy, equally actuated group
/// (Eq. 2.7-2.8), reference model G_m(s) = 1/P_m(s) (Eq. 2.10) and the auxiliary signal
/// generator denominator Lambda(s) (Eq. 2.15).
struct MatchingProblem {
  TransferFunction plant;  ///< den monic of degree n; num of degree n - n*
  Polynomial P_m;          ///< monic, Hurwitz, degree n* (the plant's relative degree)
  Polynomial Lambda;       ///< monic, Hurwitz, degree n - 1
};

/// theta* = [theta1*, theta2*, theta0*, k*, theta4*] of Eq. 2.38 for the no-failure case.
struct MatchingParameters {
  Eigen::VectorXd theta1;  ///< n-1 gains on omega1 = a(s)/Lambda(s) v0, a(s) = [1, s, ...]
  Eigen::VectorXd theta2;  ///< n-1 gains on omega2 = a(s)/Lambda(s) y
  double theta0 = 0.0;     ///< gain on y
  double k = 0.0;          ///< gain on r, k* = 1/k_p (Eq. 2.16)
  double theta4 = 0.0;     ///< failure-compensating constant, 0 without failures (after Eq. 2.37)
  /// Residual max |LHS - RHS| coefficient of Eq. 2.29 at the solution, relative to max |RHS|.
  double relative_residual = 0.0;
  /// Stacked as in Eq. 2.38 (length 2n+1).
  Eigen::VectorXd theta() const;
};

/// Solves (Lambda - theta1^T a) P - (theta2^T a + theta0 Lambda) k_p Z_a = Lambda Z_a P_m
/// (Eq. 2.29) by comparing the 2n-1 coefficients below the (cancelling) leading one: a square
/// Sylvester-type linear system in [theta1; theta2; theta0]. Throws std::invalid_argument
/// naming the polynomial that violates a degree, monic or stability condition, or when P and
/// Z_a share a root (the system is then singular, Appendix A.1 Lemma 2 needs them coprime).
MatchingParameters solve_matching(const MatchingProblem& problem);

/// True if every root of p has a negative real part (Routh-Hurwitz via the roots of the
/// companion matrix).
bool is_hurwitz(const Polynomial& p);

}  // namespace fdisim::control::mrac
