// SPDX-License-Identifier: MIT
#include "control/mrac/zoh_filter.h"

#include <cmath>
#include <stdexcept>

#include "control/mrac/state_space.h"
#include "numerics/discretize.h"

namespace fdisim::control::mrac {

ZohFilterBank::ZohFilterBank(const Polynomial& den, int channels, double dt_s) {
  if (den.degree() < 1 || std::abs(den.leading() - 1.0) > 1e-12) {
    throw std::invalid_argument("ZohFilterBank: den: expected a monic polynomial of degree >= 1");
  }
  if (channels < 1) throw std::invalid_argument("ZohFilterBank: channels: expected >= 1");
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) {
    throw std::invalid_argument("ZohFilterBank: dt_s: expected a positive step");
  }
  const StateSpace ss = controllable_canonical({Polynomial::constant(1.0), den});
  const numerics::DiscreteModel d = numerics::zoh_discretize(ss.A, ss.B, dt_s);
  Ad_ = d.Phi;
  Bd_ = d.Gamma.col(0);
  x_ = Eigen::MatrixXd::Zero(den.degree(), channels);
}

void ZohFilterBank::advance(const Eigen::VectorXd& u) { x_ = Ad_ * x_ + Bd_ * u.transpose(); }

}  // namespace fdisim::control::mrac
