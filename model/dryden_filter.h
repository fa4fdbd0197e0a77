// SPDX-License-Identifier: MIT
#pragma once

namespace fdisim::model {

/// Unit-variance Dryden shaping filters, written in the normalised distance theta = x / L
/// (x the distance flown through the frozen turbulence field, L the scale length), so that
/// their coefficients depend only on the step dtheta = V dt / L and the stationary state
/// distribution does not depend on V or L: a change of airspeed or altitude changes the
/// correlation, never the variance, and causes no transient (docs/WIND.md).
///
/// Each filter is discretised exactly for a step held constant over the interval: the
/// state transition is e^{A dtheta} and the noise added has the covariance
/// Q_d = int_0^dtheta e^{A s} B B^T e^{A^T s} ds, so the samples have exactly the
/// continuous process's covariance at the sample instants. The caller draws the N(0, 1)
/// variates (it owns the draw order) and passes them in.

/// MIL-F-8785C H_u shape, 1 / (1 + s'): x' = -x + sqrt(2) n, stationary variance 1.
class DrydenFirstOrder {
 public:
  /// Sets the state to a draw of the stationary distribution.
  void reset(double n) { x_ = n; }
  /// Advances by dtheta >= 0 and returns the new output.
  double step(double dtheta, double n);
  double output() const { return x_; }

 private:
  double x_ = 0.0;
};

/// MIL-F-8785C H_v / H_w shape, (1 + sqrt(3) s') / (1 + s')^2, as the cascade
/// x1' = -x1 + n, x2' = -x2 + x1, y = sqrt(3) x1 + (1 - sqrt(3)) x2; stationary output
/// variance 1 (state covariance [[1/2, 1/4], [1/4, 1/4]]).
class DrydenSecondOrder {
 public:
  /// Sets the state to a draw of the stationary distribution from two N(0, 1) variates.
  void reset(double n1, double n2);
  /// Advances by dtheta >= 0 with two N(0, 1) variates and returns the new output.
  double step(double dtheta, double n1, double n2);
  double output() const;

 private:
  double x1_ = 0.0;
  double x2_ = 0.0;
};

/// The lagged derivative s' / (1 + tau' s') of a sampled signal y(theta), used for the
/// MIL-F-8785C q_g and r_g filters: (y - z) / tau' with tau' z' = -z + y, the low pass
/// integrated exactly under a first-order hold of y between samples (y is piecewise linear;
/// the only approximation in the angular rates).
class LaggedDerivative {
 public:
  /// Starts at rest on y (output 0).
  void reset(double y) {
    z_ = y;
    y_prev_ = y;
  }
  /// Takes the next sample y after a step dtheta >= 0; tau > 0. Returns (y - z) / tau.
  double step(double y, double dtheta, double tau);

 private:
  double z_ = 0.0;
  double y_prev_ = 0.0;
};

/// J_n(x) = int_0^1 u^n e^{-x u} du for n = 0, 1, 2 and x >= 0, accurate to rounding for all
/// x (power series below 1, where the closed forms cancel). Exposed for tests.
struct ExpMoments {
  double j0, j1, j2;
};
ExpMoments exp_moments(double x);

}  // namespace fdisim::model
