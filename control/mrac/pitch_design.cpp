// SPDX-License-Identifier: MIT
#include "control/mrac/pitch_design.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fdisim::control::mrac {

PitchDesign design_pitch_mrac(const model::AircraftModel& model, const model::TrimPoint& trim,
                              const PitchDesignOptions& options) {
  if (options.group_surfaces.empty()) {
    throw std::invalid_argument("design_pitch_mrac: group_surfaces: expected at least one surface");
  }
  using model::EulerState;
  model::LinearizationOptions lo;
  // Rupp Eq. 2.60 order; the lateral states, heading and position are held at trim.
  lo.states = {EulerState::theta, EulerState::q, EulerState::u, EulerState::w};
  lo.outputs = {model::OutputChannel::theta};
  lo.throttle_input = false;
  model::ControlState u0;
  u0.deflection_rad = trim.deflection_rad;
  u0.throttle = trim.throttle;
  const numerics::LinearModel lin = model::linearize(model, trim.state, u0, lo);

  PitchDesign d;
  const int n_group = static_cast<int>(options.group_surfaces.size());
  d.four_state.A = lin.A;
  d.four_state.B = Eigen::MatrixXd(4, n_group);
  for (int j = 0; j < n_group; ++j) {
    const int s = options.group_surfaces[static_cast<std::size_t>(j)];
    if (s < 0 || s >= lin.B.cols()) {
      throw std::invalid_argument("design_pitch_mrac: group_surfaces: index out of range");
    }
    d.four_state.B.col(j) = lin.B.col(s);
  }
  d.four_state.C = lin.C.row(0);
  d.four_state.D = 0.0;
  d.equal_actuation = d.four_state;
  d.equal_actuation.B = d.four_state.B.rowwise().sum();  // equal actuation (Rupp Fig. 3)
  d.full_tf = to_transfer_function(d.equal_actuation);

  // Rupp Eq. 2.68: the Gramians of the group's multi-input model; the reduced single-input
  // plant is then the reduced model's columns summed, as for the full one.
  const BalancedTruncation bt =
      balanced_truncation(d.four_state, options.reduce_order > 0 ? options.reduce_order : 4);
  d.hankel_singular_values = bt.hankel_singular_values;
  if (options.reduce_order > 0) {
    StateSpace red = bt.reduced;
    red.B = bt.reduced.B.rowwise().sum();
    d.design_tf = to_transfer_function(red);
  } else {
    d.design_tf = d.full_tf;
  }
  d.problem = {d.design_tf, Polynomial::from_real_roots(options.P_m_roots),
               Polynomial::from_real_roots(options.Lambda_roots)};
  d.matching = solve_matching(d.problem);
  return d;
}

ProjectionBox projection_box(const PitchDesign& d, double margin, double travel_rad) {
  if (!(margin >= 0.0 && margin < 1.0)) {
    throw std::invalid_argument("projection_box: margin: expected a value in [0, 1)");
  }
  if (d.four_state.B.cols() < 1 || !(travel_rad >= 0.0)) {
    throw std::invalid_argument("projection_box: expected a group and a travel >= 0");
  }
  ProjectionBox box;
  const Eigen::RowVectorXd b = d.four_state.B.row(1).cwiseAbs();  // x = [theta, q, u, w]
  box.c_min = d.four_state.B.cols() > 1 ? b.minCoeff() / b.sum() : 1.0;
  const Eigen::VectorXd t = d.matching.theta();
  const int n = d.problem.Lambda.degree() + 1;
  box.theta_min.resize(t.size());
  box.theta_max.resize(t.size());
  const Polynomial z = d.problem.plant.num.monic();
  for (int i = 0; i < n - 1; ++i) {  // theta1: the coefficients of Lambda - Z_p
    const double w = margin * std::abs(z.coeff(i));
    box.theta_min(i) = t(i) - w;
    box.theta_max(i) = t(i) + w;
  }
  for (int i = n - 1; i < 2 * n; ++i) {  // theta2, theta0, k: theta* / c, c in [c_min, 1]
    const double a = t(i);
    const double b_end = t(i) / box.c_min;
    const double w = margin * std::abs(t(i));
    box.theta_min(i) = std::min(a, b_end) - w;
    box.theta_max(i) = std::max(a, b_end) + w;
  }
  const double w4 = (1.0 + margin) * (1.0 - box.c_min) / box.c_min * travel_rad;
  box.theta_min(2 * n) = -w4;
  box.theta_max(2 * n) = w4;
  return box;
}

}  // namespace fdisim::control::mrac
