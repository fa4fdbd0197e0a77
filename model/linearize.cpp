// SPDX-License-Identifier: MIT
#include "model/linearize.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace fdisim::model {
namespace {

constexpr std::array<const char*, kEulerStates> kStateNames = {
    "u", "v", "w", "p", "q", "r", "phi", "theta", "psi", "north", "east", "down"};
constexpr std::array<const char*, 13> kOutputNames = {
    "V", "alpha", "beta", "p", "q", "r", "ax", "ay", "az", "phi", "theta", "psi", "altitude"};

int index_of(EulerState s) { return static_cast<int>(s); }

ControlState controls_from(const ControlState& u0, const Eigen::VectorXd& du, int n_surfaces,
                           bool throttle_input) {
  ControlState u = u0;
  for (int i = 0; i < n_surfaces; ++i) u.deflection_rad[i] += du[i];
  if (throttle_input) u.throttle += du[n_surfaces];
  return u;
}

}  // namespace

std::string name_of(EulerState s) { return kStateNames[static_cast<std::size_t>(s)]; }
std::string name_of(OutputChannel c) { return kOutputNames[static_cast<std::size_t>(c)]; }

std::vector<OutputChannel> sfdi_outputs() {
  return {OutputChannel::airspeed, OutputChannel::alpha, OutputChannel::beta,
          OutputChannel::p,        OutputChannel::q,     OutputChannel::r,
          OutputChannel::ax,       OutputChannel::ay,    OutputChannel::az};
}

EulerStateVector euler_state_of(const RigidBodyState& x) {
  EulerStateVector z;
  z.segment<3>(0) = x.velocity_B_mps;
  z.segment<3>(3) = x.omega_B_radps;
  z.segment<3>(6) = euler_321_rad(x.q_NB);
  z.segment<3>(9) = x.position_N_m;
  return z;
}

RigidBodyState rigid_body_state_of(const EulerStateVector& z) {
  RigidBodyState x;
  x.velocity_B_mps = z.segment<3>(0);
  x.omega_B_radps = z.segment<3>(3);
  x.q_NB = quaternion_from_euler_321(z[6], z[7], z[8]);
  x.position_N_m = z.segment<3>(9);
  return x;
}

EulerStateVector euler_state_derivative(const AircraftModel& model, const EulerStateVector& z,
                                        const ControlState& u, const Eigen::Vector3d& wind_N_mps) {
  const RigidBodyState x = rigid_body_state_of(z);
  const RigidBodyDerivative d = model.derivative(x, u, wind_N_mps);
  EulerStateVector dz;
  dz.segment<3>(0) = d.velocity_B_mps2;  // SFDI Eq. (2a)
  dz.segment<3>(3) = d.omega_B_radps2;   // SFDI Eq. (2b)
  // SFDI Eq. (2c): Euler-angle kinematics (singular at theta = +-90 deg).
  const double sphi = std::sin(z[6]), cphi = std::cos(z[6]);
  const double tth = std::tan(z[7]), cth = std::cos(z[7]);
  const double p = z[3], q = z[4], r = z[5];
  dz[6] = p + sphi * tth * q + cphi * tth * r;
  dz[7] = cphi * q - sphi * r;
  dz[8] = (sphi * q + cphi * r) / cth;
  dz.segment<3>(9) = d.position_N_mps;  // SFDI Eq. (2d)
  return dz;
}

double output_value(const AircraftModel& model, const EulerStateVector& z, const ControlState& u,
                    const Eigen::Vector3d& wind_N_mps, OutputChannel channel) {
  const RigidBodyState x = rigid_body_state_of(z);
  const AirData air = model.air_data(x, wind_N_mps);  // SFDI Eq. (1a)-(1c)
  switch (channel) {
    case OutputChannel::airspeed:
      return air.airspeed_mps;
    case OutputChannel::alpha:
      return air.alpha_rad;
    case OutputChannel::beta:
      return air.beta_rad;
    case OutputChannel::p:
      return z[3];
    case OutputChannel::q:
      return z[4];
    case OutputChannel::r:
      return z[5];
    case OutputChannel::ax:
    case OutputChannel::ay:
    case OutputChannel::az: {
      const Eigen::Vector3d f = model.specific_force_B(model.forces_moments(x, u, air));
      return f[static_cast<int>(channel) - static_cast<int>(OutputChannel::ax)];
    }
    case OutputChannel::phi:
      return z[6];
    case OutputChannel::theta:
      return z[7];
    case OutputChannel::psi:
      return z[8];
    case OutputChannel::altitude:
      return -z[11];
  }
  return 0.0;
}

Eigen::MatrixXd central_difference_jacobian(
    const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& f, const Eigen::VectorXd& z0,
    double relative_step) {
  const Eigen::VectorXd f0 = f(z0);
  Eigen::MatrixXd J(f0.size(), z0.size());
  for (int j = 0; j < z0.size(); ++j) {
    const double h = relative_step * std::max(1.0, std::abs(z0[j]));
    Eigen::VectorXd zp = z0, zm = z0;
    zp[j] += h;
    zm[j] -= h;
    J.col(j) = (f(zp) - f(zm)) / (2.0 * h);
  }
  return J;
}

numerics::LinearModel linearize(const AircraftModel& model, const RigidBodyState& x0,
                                const ControlState& u0, const LinearizationOptions& options) {
  const int n_surfaces = static_cast<int>(model.params().surfaces.size());
  if (u0.deflection_rad.size() != n_surfaces) {
    std::ostringstream msg;
    msg << "linearize: u0.deflection_rad must have one entry per surface (" << n_surfaces
        << "), found " << u0.deflection_rad.size();
    throw std::invalid_argument(msg.str());
  }
  if (options.states.empty()) throw std::invalid_argument("linearize: options.states is empty");
  if (options.outputs.empty()) throw std::invalid_argument("linearize: options.outputs is empty");
  if (!(options.relative_step > 0.0)) {
    throw std::invalid_argument("linearize: options.relative_step must be > 0");
  }
  std::array<bool, kEulerStates> seen{};
  for (EulerState s : options.states) {
    if (seen[static_cast<std::size_t>(index_of(s))]) {
      throw std::invalid_argument("linearize: state " + name_of(s) + " listed twice");
    }
    seen[static_cast<std::size_t>(index_of(s))] = true;
  }

  const int n = static_cast<int>(options.states.size());
  const int m = n_surfaces + (options.throttle_input ? 1 : 0);
  const int p = static_cast<int>(options.outputs.size());
  const EulerStateVector z0 = euler_state_of(x0);

  // dx and du stacked into one argument, so one Jacobian gives [A B; C D].
  auto f = [&](const Eigen::VectorXd& arg) {
    EulerStateVector z = z0;
    for (int i = 0; i < n; ++i) z[index_of(options.states[static_cast<std::size_t>(i)])] += arg[i];
    const ControlState u = controls_from(u0, arg.tail(m), n_surfaces, options.throttle_input);
    const EulerStateVector dz = euler_state_derivative(model, z, u, options.wind_N_mps);
    Eigen::VectorXd out(n + p);
    for (int i = 0; i < n; ++i) out[i] = dz[index_of(options.states[static_cast<std::size_t>(i)])];
    for (int k = 0; k < p; ++k) {
      out[n + k] = output_value(model, z, u, options.wind_N_mps,
                                options.outputs[static_cast<std::size_t>(k)]);
    }
    return out;
  };
  // Relative steps are taken on the operating point's values, not on the zero perturbation.
  Eigen::VectorXd scale(n + m);
  for (int i = 0; i < n; ++i) scale[i] = z0[index_of(options.states[static_cast<std::size_t>(i)])];
  for (int i = 0; i < n_surfaces; ++i) scale[n + i] = u0.deflection_rad[i];
  if (options.throttle_input) scale[n + n_surfaces] = u0.throttle;
  Eigen::MatrixXd J(n + p, n + m);
  for (int j = 0; j < n + m; ++j) {
    const double h = options.relative_step * std::max(1.0, std::abs(scale[j]));
    Eigen::VectorXd ap = Eigen::VectorXd::Zero(n + m), am = Eigen::VectorXd::Zero(n + m);
    ap[j] = h;
    am[j] = -h;
    J.col(j) = (f(ap) - f(am)) / (2.0 * h);
  }

  numerics::LinearModel lm;
  lm.A = J.topLeftCorner(n, n);
  lm.B = J.topRightCorner(n, m);
  lm.C = J.bottomLeftCorner(p, n);
  lm.D = J.bottomRightCorner(p, m);
  for (EulerState s : options.states) lm.state_names.push_back(name_of(s));
  for (int i = 0; i < n_surfaces; ++i) {
    lm.input_names.push_back(model.params().surfaces[static_cast<std::size_t>(i)].name);
  }
  if (options.throttle_input) lm.input_names.push_back("throttle");
  for (OutputChannel c : options.outputs) lm.output_names.push_back(name_of(c));
  lm.x_op = scale.head(n);
  lm.u_op = scale.tail(m);
  lm.y_op.resize(p);
  for (int k = 0; k < p; ++k) {
    lm.y_op[k] = output_value(model, z0, u0, options.wind_N_mps,
                              options.outputs[static_cast<std::size_t>(k)]);
  }
  return lm;
}

}  // namespace fdisim::model
