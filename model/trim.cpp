// SPDX-License-Identifier: MIT
#include "model/trim.h"
#include "numerics/units.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include <Eigen/Dense>

namespace fdisim::model {
namespace {

using fdisim::numerics::kPi;
constexpr double kTolerance = 1e-10;  // max |acceleration| [m/s^2, rad/s^2]
constexpr int kMaxIterations = 100;
constexpr double kFiniteDifference = 1e-6;  // [rad] and [-] (throttle)
constexpr double kMaxAlphaStep_rad = 0.1;   // keeps early Newton steps in the sane range

using Unknowns = Eigen::Matrix<double, 5, 1>;  // alpha, elevator, aileron (diff.), rudder, throttle
using Residual = Eigen::Matrix<double, 5, 1>;  // u_dot, w_dot, p_dot, q_dot, r_dot

class TrimProblem {
 public:
  TrimProblem(const AircraftModel& model, const TrimRequest& request)
      : model_(model), request_(request) {}

  RigidBodyState state(const Unknowns& z) const {
    // Wings level, beta = 0, flight path angle 0: pitch = alpha.
    RigidBodyState x;
    x.position_N_m = Eigen::Vector3d(0.0, 0.0, -request_.altitude_m);
    x.velocity_B_mps = request_.airspeed_mps * Eigen::Vector3d(std::cos(z[0]), 0.0, std::sin(z[0]));
    x.q_NB = quaternion_from_euler_321(0.0, z[0], request_.heading_rad);
    return x;
  }

  ControlState controls(const Unknowns& z) const {
    const auto& surfaces = model_.params().surfaces;
    ControlState u;
    u.deflection_rad.setZero(static_cast<int>(surfaces.size()));
    for (std::size_t i = 0; i < surfaces.size(); ++i) {
      const SurfaceParams& s = surfaces[i];
      double d = 0.0;
      if (s.group == "elevator") {
        d = z[1];
      } else if (s.group == "aileron") {
        // Differential: each aileron in the sense of its own roll effectiveness.
        d = s.dCl > 0.0 ? z[2] : (s.dCl < 0.0 ? -z[2] : 0.0);
      } else if (s.group == "rudder") {
        d = z[3];
      }
      u.deflection_rad[static_cast<int>(i)] = d;
    }
    u.throttle = z[4];
    return u;
  }

  RigidBodyDerivative derivative(const Unknowns& z) const {
    return model_.derivative(state(z), controls(z), Eigen::Vector3d::Zero());
  }

  Residual residual(const Unknowns& z) const {
    const RigidBodyDerivative d = derivative(z);
    Residual r;
    r << d.velocity_B_mps2.x(), d.velocity_B_mps2.z(), d.omega_B_radps2;
    return r;
  }

 private:
  const AircraftModel& model_;
  TrimRequest request_;
};

std::string deg(double rad) {
  std::ostringstream s;
  s << rad * 180.0 / kPi << " deg";
  return s.str();
}

}  // namespace

TrimPoint trim_straight_and_level(const AircraftModel& model, const TrimRequest& request) {
  if (!(request.airspeed_mps > 0.0) || !std::isfinite(request.airspeed_mps)) {
    std::ostringstream msg;
    msg << "trim.airspeed_mps must be > 0, found " << request.airspeed_mps;
    throw std::invalid_argument(msg.str());
  }
  if (!std::isfinite(request.altitude_m) || !std::isfinite(request.heading_rad)) {
    throw std::invalid_argument("trim.altitude_m and trim.heading_rad must be finite");
  }

  const TrimProblem problem(model, request);
  Unknowns z;
  z << 0.0, 0.0, 0.0, 0.0, 0.5;
  Residual r = problem.residual(z);
  int iteration = 0;
  for (; iteration < kMaxIterations && !(r.cwiseAbs().maxCoeff() < kTolerance); ++iteration) {
    Eigen::Matrix<double, 5, 5> J;
    for (int j = 0; j < 5; ++j) {
      Unknowns zp = z, zm = z;
      zp[j] += kFiniteDifference;
      zm[j] -= kFiniteDifference;
      J.col(j) = (problem.residual(zp) - problem.residual(zm)) / (2.0 * kFiniteDifference);
    }
    // Least-squares solve: a group the aircraft lacks leaves a zero column (and its equation
    // is then satisfied by symmetry), which a plain LU would call singular.
    Unknowns dz = -J.completeOrthogonalDecomposition().solve(r);
    if (!dz.allFinite()) break;
    if (std::abs(dz[0]) > kMaxAlphaStep_rad) dz *= kMaxAlphaStep_rad / std::abs(dz[0]);
    // Backtracking keeps the residual norm decreasing.
    double lambda = 1.0;
    Residual r_new = problem.residual(z + dz);
    while (!(r_new.norm() < r.norm()) && lambda > 1e-4) {
      lambda *= 0.5;
      r_new = problem.residual(z + lambda * dz);
    }
    z += lambda * dz;
    r = r_new;
  }

  if (!(r.cwiseAbs().maxCoeff() < kTolerance)) {
    std::ostringstream msg;
    msg << "trim did not converge at airspeed " << request.airspeed_mps << " m/s after "
        << iteration << " Newton iterations: largest acceleration left " << r.cwiseAbs().maxCoeff()
        << " (alpha " << deg(z[0]) << ", throttle " << z[4] << ")";
    throw std::runtime_error(msg.str());
  }

  TrimPoint trim;
  trim.state = problem.state(z);
  const ControlState u = problem.controls(z);
  trim.deflection_rad = u.deflection_rad;
  trim.throttle = u.throttle;
  trim.alpha_rad = z[0];
  const RigidBodyDerivative d = problem.derivative(z);
  trim.residual_norm = std::sqrt(d.velocity_B_mps2.squaredNorm() + d.omega_B_radps2.squaredNorm());

  if (!(trim.throttle >= 0.0 && trim.throttle <= 1.0)) {
    std::ostringstream msg;
    msg << "trim at airspeed " << request.airspeed_mps << " m/s needs throttle " << trim.throttle
        << ", outside [0, 1] (alpha " << deg(trim.alpha_rad) << ")";
    throw std::runtime_error(msg.str());
  }
  const auto& surfaces = model.params().surfaces;
  for (std::size_t i = 0; i < surfaces.size(); ++i) {
    const SurfaceParams& s = surfaces[i];
    const double d_i = trim.deflection_rad[static_cast<int>(i)];
    if (d_i < s.min_rad || d_i > s.max_rad) {
      std::ostringstream msg;
      msg << "trim at airspeed " << request.airspeed_mps << " m/s needs surface '" << s.name
          << "' at " << deg(d_i) << ", outside [" << deg(s.min_rad) << ", " << deg(s.max_rad)
          << "]";
      throw std::runtime_error(msg.str());
    }
  }
  return trim;
}

}  // namespace fdisim::model
