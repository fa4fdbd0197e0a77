// SPDX-License-Identifier: MIT
// The continuous filters of the MRAC (auxiliary signal generators a(s)/Lambda(s), Rupp Eq.
// 2.15, and the reference model 1/P_m(s), Eq. 2.10) run at the coordinator's fixed step.
#pragma once

#include <Eigen/Dense>

#include "control/mrac/polynomial.h"

namespace fdisim::control::mrac {

/// A bank of identical filters [1, s, ..., s^(d-1)]^T / den(s) (den monic of degree d), one per
/// channel, in controllable canonical form so that the state of channel c *is* the vector
/// a(s)/den(s) u_c: row 0 is 1/den(s) u_c (the reference model output when den = P_m), all rows
/// are omega = a(s)/Lambda(s) u when den = Lambda.
///
/// Discretisation: exact zero-order hold of that realisation, x[k+1] = Ad x[k] + Bd u[k] with
/// [Ad Bd; 0 1] = expm([A B; 0 0] dt). Why ZOH: inside the fixed-step coordinator every input
/// (r, y, v0) is a sample held for one step, which is exactly ZOH's assumption, so the discrete
/// filter's samples equal the continuous filter's response to the held input (no warping of the
/// poles, e^{p dt} maps stable to stable for any dt, DC gain exact). All filters are strictly
/// proper, so the output at step k depends on inputs up to k-1 only: no algebraic loop between
/// omega1 and v0 (Eq. 2.15 / 2.19).
class ZohFilterBank {
 public:
  ZohFilterBank(const Polynomial& den, int channels, double dt_s);

  /// d x channels; column c is a(s)/den(s) u_c at the current step.
  const Eigen::MatrixXd& states() const { return x_; }
  /// Row 0: 1/den(s) u_c for every channel.
  Eigen::VectorXd first_row() const { return x_.row(0).transpose(); }
  /// Advances one step with input u (one value per channel) held over the step.
  void advance(const Eigen::VectorXd& u);
  void advance(double u) { advance(Eigen::VectorXd::Constant(1, u)); }

  const Eigen::MatrixXd& Ad() const { return Ad_; }
  const Eigen::VectorXd& Bd() const { return Bd_; }

 private:
  Eigen::MatrixXd Ad_;
  Eigen::VectorXd Bd_;
  Eigen::MatrixXd x_;
};

}  // namespace fdisim::control::mrac
