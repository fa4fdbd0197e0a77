// SPDX-License-Identifier: MIT
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "model/aircraft_model.h"
#include "numerics/linear_model.h"

namespace fdisim::model {

/// The 12 Euler-angle state coordinates of SFDI Sec. 2, x = (u v w p q r phi theta psi x y z),
/// with the position in NED (x north, y east, z down).
enum class EulerState : int { u, v, w, p, q, r, phi, theta, psi, north, east, down };
inline constexpr int kEulerStates = 12;
using EulerStateVector = Eigen::Matrix<double, kEulerStates, 1>;

/// Output channels a linearisation can keep. The first nine are SFDI Eq. (5).
enum class OutputChannel : int {
  airspeed,  ///< V [m/s]
  alpha,     ///< [rad]
  beta,      ///< [rad]
  p,         ///< [rad/s]
  q,         ///< [rad/s]
  r,         ///< [rad/s]
  ax,        ///< specific force, body x [m/s^2]
  ay,        ///< [m/s^2]
  az,        ///< [m/s^2]
  phi,       ///< [rad]
  theta,     ///< [rad]
  psi,       ///< [rad]
  altitude,  ///< -z [m]
};

/// Name of a state or an output coordinate ("u", "theta", "V", "ax", ...).
std::string name_of(EulerState s);
std::string name_of(OutputChannel c);

/// The outputs of SFDI Eq. (5): y = (V alpha beta p q r ax ay az).
std::vector<OutputChannel> sfdi_outputs();

/// What to linearise. States left out are held at their operating-point values (for example
/// psi and the position, which the aerodynamics do not see without wind). Inputs: every
/// surface deflection in aircraft order [rad], then the throttle [-] if `throttle_input`.
struct LinearizationOptions {
  std::vector<EulerState> states = {EulerState::u,     EulerState::v,     EulerState::w,
                                    EulerState::p,     EulerState::q,     EulerState::r,
                                    EulerState::phi,   EulerState::theta, EulerState::psi,
                                    EulerState::north, EulerState::east,  EulerState::down};
  std::vector<OutputChannel> outputs = sfdi_outputs();
  bool throttle_input = true;
  /// Central-difference step, relative: h_j = step * max(1, |z_j|).
  double relative_step = 1e-5;
  Eigen::Vector3d wind_N_mps = Eigen::Vector3d::Zero();  ///< held constant
};

/// Euler-coordinate state of a rigid body state (angles 3-2-1 of q_NB) and back.
EulerStateVector euler_state_of(const RigidBodyState& x);
RigidBodyState rigid_body_state_of(const EulerStateVector& x);

/// SFDI Eq. (2a)-(2d) in Euler coordinates, the forces and moments from AircraftModel.
EulerStateVector euler_state_derivative(const AircraftModel& model, const EulerStateVector& x,
                                        const ControlState& u, const Eigen::Vector3d& wind_N_mps);

/// One output channel, SFDI Eq. (1) and (5) (the accelerometers measure the specific force).
double output_value(const AircraftModel& model, const EulerStateVector& x, const ControlState& u,
                    const Eigen::Vector3d& wind_N_mps, OutputChannel channel);

/// Central-difference Jacobian of f at z0: column j = (f(z0 + h_j e_j) - f(z0 - h_j e_j)) / 2 h_j,
/// h_j = relative_step * max(1, |z0_j|).
Eigen::MatrixXd central_difference_jacobian(
    const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& f, const Eigen::VectorXd& z0,
    double relative_step = 1e-5);

/// SFDI Eq. (7): d(dx)/dt = A dx + B du, dy = C dx + D du of the model at (x0, u0), by central
/// differences, with the names of the coordinates and the operating point (x_op: the chosen
/// Euler states of x0, u_op: u0's deflections and throttle, y_op: the outputs there).
/// Throws std::invalid_argument if u0 does not have one deflection per surface, a state is
/// listed twice, or no state or output is asked for.
numerics::LinearModel linearize(const AircraftModel& model, const RigidBodyState& x0,
                                const ControlState& u0, const LinearizationOptions& options = {});

}  // namespace fdisim::model
