// SPDX-License-Identifier: MIT
#pragma once

#include <Eigen/Core>

#include "diagnosis/sfdi/observer_model.h"
#include "model/wind_model.h"

namespace fdisim::diagnosis::sfdi {

/// Turbulence as process noise for the gain design: the observer neglects w (SFDI Eq. 8a/9a),
/// so the Kalman design must carry it as noise, Qc += E diag(intensity) E'.
/// Inputs w = (u_g v_g w_g p_g q_g r_g), body axes.
struct TurbulenceNoise {
  Eigen::Matrix<double, kObserverStates, 6> E = Eigen::Matrix<double, kObserverStates, 6>::Zero();
  /// White-noise intensities of the six inputs [(m/s^2)^2 s for u,v,w; (rad/s)^2 s for p,q,r].
  Eigen::Matrix<double, 6, 1> intensity = Eigen::Matrix<double, 6, 1>::Zero();
  /// rms of the six turbulence components measured on the plant's WindModel [m/s, rad/s].
  Eigen::Matrix<double, 6, 1> rms = Eigen::Matrix<double, 6, 1>::Zero();
};

/// The Dryden turbulence `dryden` (its wingspan is taken from the aircraft) at the model's trim
/// airspeed and altitude, as process noise on the observer states:
/// - linear part: the observer's u, v, w track the air-relative velocity (the air data
///   correct them), so a gust enters as -d(v_g)/dt. For a first-order Markov component of rms
///   sigma and time constant tau = L / V (u_g' = -u_g / tau + n), the white driving noise has
///   intensity 2 sigma^2 / tau; E is the identity on (u v w). (The second-order v_g, w_g
///   filters are taken as first-order with the same L: an approximation.)
/// - rotational part: p_g, q_g, r_g enter the damping as omega - omega_g (plant), E is the
///   Jacobian of Eq. (2a)/(2b) with respect to omega_g (central differences) and each input
///   is taken as white with its low-frequency level 2 sigma^2 tau, tau = 4 b / (pi V) for
///   p_g, q_g and 3 b / (pi V) for r_g (MIL-F-8785C filter time constants).
/// The rms values come from the plant's own WindModel run at the trim condition with a fixed
/// seed (`samples` steps of 5 ms), so they follow whatever that model does.
TurbulenceNoise turbulence_noise(const ObserverModel& model, model::DrydenParams dryden,
                                 int samples = 60000);

}  // namespace fdisim::diagnosis::sfdi
