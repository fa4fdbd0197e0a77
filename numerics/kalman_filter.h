// SPDX-License-Identifier: MIT
#pragma once

#include <Eigen/Dense>

#include "numerics/discrete_model.h"

namespace fdisim::numerics {

/// Discrete Kalman filter of Rupp Eq. 3.12-3.17 for x(t+1) = Phi x + Gamma u + G_v v,
/// y = C x + D u + r (Rupp's F, G, H are Phi, Gamma, C), with uncorrelated system and
/// measurement noise (R_vr = 0: the thesis gives no R_vr in Eq. 3.38, so the R_vr terms of
/// Eq. 3.16-3.17 vanish).
///
/// One step is update(y(t), u(t)) (data update, Eq. 3.12-3.15) then predict(u(t))
/// (Eq. 3.16-3.17). update() also leaves the residual, its covariance and the log of the
/// residual density of Eq. 3.31 for the hypothesis test.
class KalmanFilter {
 public:
  struct Params {
    DiscreteModel model;
    Eigen::MatrixXd Gv;      ///< n x n_v noise input; empty = model.Gamma (noise on the inputs)
    Eigen::MatrixXd Rv;      ///< n_v x n_v system noise covariance
    Eigen::MatrixXd Rr;      ///< p x p measurement noise covariance, > 0
    Eigen::MatrixXd Sigma0;  ///< n x n initial prediction error covariance, Sigma(0|-1)
    Eigen::VectorXd x0;      ///< xhat(0|-1); empty = 0
  };

  explicit KalmanFilter(Params params);

  /// Data update with the measurement y(t); u(t) only enters through D.
  void update(const Eigen::VectorXd& y, const Eigen::VectorXd& u);
  /// Prediction to t+1 with the input u(t).
  void predict(const Eigen::VectorXd& u);
  /// Restart from a given prediction (used when a hierarchical level comes on line).
  void set_prediction(const Eigen::VectorXd& x_pred, const Eigen::MatrixXd& Sigma_pred);

  const Params& params() const { return params_; }
  const Eigen::VectorXd& x_predicted() const { return x_pred_; }      ///< xhat(t|t-1)
  const Eigen::MatrixXd& Sigma_predicted() const { return S_pred_; }  ///< Sigma(t|t-1)
  const Eigen::VectorXd& x_filtered() const { return x_filt_; }       ///< xhat(t|t)
  const Eigen::MatrixXd& Sigma_filtered() const { return S_filt_; }   ///< Sigma(t|t)
  const Eigen::MatrixXd& gain() const { return L_; }                  ///< L(t), Eq. 3.14
  const Eigen::VectorXd& residual() const { return r_; }              ///< y - C xhat(t|t-1) - D u
  const Eigen::MatrixXd& residual_covariance() const { return Q_; }   ///< Q(t), Eq. 3.15
  double log_density() const { return log_density_; }                 ///< ln f, Eq. 3.31
  double nis() const { return nis_; }  ///< r^T Q^-1 r of the last data update

 private:
  Params params_;
  Eigen::MatrixXd GvRvGvT_;
  Eigen::VectorXd x_pred_, x_filt_, r_;
  Eigen::MatrixXd S_pred_, S_filt_, L_, Q_;
  double log_density_ = 0.0;
  double nis_ = 0.0;
};

}  // namespace fdisim::numerics
