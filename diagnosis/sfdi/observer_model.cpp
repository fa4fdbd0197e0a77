// SPDX-License-Identifier: MIT
#include "diagnosis/sfdi/observer_model.h"

#include <cmath>
#include <utility>

namespace fdisim::diagnosis::sfdi {

using model::EulerState;

ObserverModel::ObserverModel(model::AircraftParams params, const model::TrimPoint& trim)
    : model_(std::move(params)), trim_(trim), trim_full_(model::euler_state_of(trim.state)) {}

ObserverState ObserverModel::trim_state() const { return trim_full_.head<kObserverStates>(); }

model::ControlState ObserverModel::trim_controls() const {
  model::ControlState u;
  u.deflection_rad = trim_.deflection_rad;
  u.throttle = trim_.throttle;
  return u;
}

model::EulerStateVector ObserverModel::full_state(const ObserverState& x) const {
  model::EulerStateVector z = trim_full_;
  z.head<kObserverStates>() = x;
  return z;
}

ObserverState ObserverModel::derivative(const ObserverState& x,
                                        const model::ControlState& u) const {
  return model::euler_state_derivative(model_, full_state(x), u, Eigen::Vector3d::Zero())
      .head<kObserverStates>();
}

OutputVector ObserverModel::output(const ObserverState& x, const model::ControlState& u) const {
  const model::EulerStateVector z = full_state(x);
  const model::RigidBodyState rb = model::rigid_body_state_of(z);
  const model::AirData air = model_.air_data(rb, Eigen::Vector3d::Zero());  // SFDI Eq. (1)
  const Eigen::Vector3d f = model_.specific_force_B(model_.forces_moments(rb, u, air));
  OutputVector y;
  y << air.airspeed_mps, air.alpha_rad, air.beta_rad, x[3], x[4], x[5], f.x(), f.y(), f.z();
  return y;
}

ObserverState ObserverModel::propagate(const ObserverState& x, const model::ControlState& u,
                                       double dt_s, int substeps) const {
  const double h = dt_s / substeps;
  ObserverState y = x;
  for (int i = 0; i < substeps; ++i) {
    const ObserverState k1 = derivative(y, u);
    const ObserverState k2 = derivative(y + 0.5 * h * k1, u);
    const ObserverState k3 = derivative(y + 0.5 * h * k2, u);
    const ObserverState k4 = derivative(y + h * k3, u);
    y = y + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return y;
}

double ObserverModel::heading_rate(const ObserverState& x) const {
  const double phi = x[6], theta = x[7];
  return (x[4] * std::sin(phi) + x[5] * std::cos(phi)) / std::cos(theta);  // SFDI Eq. (2c)
}

numerics::LinearModel ObserverModel::linearize(bool attitude_outputs, bool heading) const {
  model::LinearizationOptions opt;
  opt.states = {EulerState::u, EulerState::v, EulerState::w,   EulerState::p,
                EulerState::q, EulerState::r, EulerState::phi, EulerState::theta};
  opt.outputs = model::sfdi_outputs();
  if (attitude_outputs) {
    opt.outputs.push_back(model::OutputChannel::phi);
    opt.outputs.push_back(model::OutputChannel::theta);
  }
  if (heading) {
    opt.states.push_back(EulerState::psi);
    opt.outputs.push_back(model::OutputChannel::psi);
  }
  return model::linearize(model_, trim_.state, trim_controls(), opt);
}

}  // namespace fdisim::diagnosis::sfdi
