// SPDX-License-Identifier: MIT
#include "control/mrac/pitch_design.h"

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

}  // namespace fdisim::control::mrac
