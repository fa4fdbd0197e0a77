// SPDX-License-Identifier: MIT
#pragma once

#include <Eigen/Core>

#include "numerics/dare.h"
#include "numerics/linear_model.h"

namespace fdisim::diagnosis::sfdi {

/// Which observer: the integrator-augmented one of SFDI Eq. (9) (KFI) or the standard one of
/// Eq. (8) (KF), same gain design, no integrators (Sec. 4.1).
enum class ObserverVariant { kfi, kf };

/// Noise model the constant gain is designed for (a steady-state Kalman filter, SFDI Sec. 3).
struct GainDesign {
  /// Per state of the linear model: sqrt of the continuous process-noise spectral density
  /// [unit/s/sqrt(Hz)]. Stands for turbulence and model error, which the observer neglects.
  Eigen::VectorXd process_std;
  /// Per integrated output: sqrt of the spectral density of the integrators' random walk
  /// [unit/sqrt(s)]; sets how fast y_I follows a fault. Ignored by the KF variant. KFI: the
  /// first integrator_std.size() outputs carry an integrator (all of them in the paper; the
  /// attitude aiding rows that follow the nine of Eq. 5 carry none).
  Eigen::VectorXd integrator_std;
  /// Per output: measurement noise standard deviation per sample [unit].
  Eigen::VectorXd measurement_std;
  /// Optional (empty or n x n): continuous process-noise spectral density added to
  /// diag(process_std^2), e.g. turbulence E W E' (turbulence_noise.h).
  Eigen::MatrixXd process_density_extra;
};

/// The designed gain and what it was designed on (for tests and inspection).
struct ObserverGain {
  ObserverVariant variant = ObserverVariant::kfi;
  /// Measurement-update gain: (n + p_I) x p for KFI, rows (K1; K2); n x p for KF. It multiplies
  /// the innovation y_m - (y_hat + y_I), so it is minus the paper's K of Eq. (9e).
  Eigen::MatrixXd K;
  Eigen::MatrixXd Phi, Gamma, C, D;  ///< the (augmented) discrete model the gain is for
  Eigen::MatrixXd P_prior;           ///< steady-state prediction covariance
  numerics::DareSolution dare;
  /// Spectral radius of (I - K C) Phi, the error dynamics of the filter; < 1 when stable.
  double closed_loop_radius = 0.0;
};

/// Steady-state Kalman gain for the discretised linear model (SFDI Eq. 7; augmented by one
/// integrator per output for KFI: x_I' = w_I, y = C x + D u + x_I). Throws
/// std::invalid_argument on sizes that do not match the model or non-positive noise.
ObserverGain design_observer_gain(const numerics::LinearModel& model, double dt_s,
                                  const GainDesign& design, ObserverVariant variant);

}  // namespace fdisim::diagnosis::sfdi
