// SPDX-License-Identifier: MIT
#pragma once

#include <vector>

#include <Eigen/Dense>

#include "numerics/discrete_model.h"

namespace fdisim::diagnosis {

/// What the failure parameter of an EMMAE hypothesis is (Rupp Sec. 4.2).
enum class FailureParameterKind {
  actuator_position,  ///< input i locked at u_bar_i (Rupp Eq. 4.38-4.47)
  sensor_output,      ///< output i replaced by y_bar_i (Rupp Eq. 4.48-4.58)
};

/// The augmented model z = [x; theta] of one EMMAE hypothesis, built on the healthy discrete
/// model x(t+1) = F x + G u, y = H x + D u (Rupp Eq. 4.36):
/// - actuator i (Eq. 4.38, 4.41): f_z = [F x + G^(0,i) u + G^(i) u_bar_i; u_bar_i],
///   h = H x + D^(0,i) u + D^(i) u_bar_i (D = 0 in the thesis);
/// - sensor i (Eq. 4.49, 4.52): f_z = [F x + G u; y_bar_i],
///   h = H^(i,0) x + D^(i,0) u + e_i y_bar_i. The extracted Eq. 4.48 reads sigma_S H y_bar,
///   which does not type-check (y_bar has p entries); Eq. 4.57 (C_theta = e_i) fixes the
///   meaning: the failed sensor outputs y_bar_i.
/// Both are linear in z, so the EKF Jacobians (Eq. 4.43-4.46, 4.54-4.57) are constant; they
/// are still written out and tested against finite differences of f_z and h.
class FailureParameterModel {
 public:
  FailureParameterModel(numerics::DiscreteModel healthy, FailureParameterKind kind, int index);

  Eigen::VectorXd f(const Eigen::VectorXd& z, const Eigen::VectorXd& u) const;
  Eigen::VectorXd h(const Eigen::VectorXd& z, const Eigen::VectorXd& u) const;
  Eigen::MatrixXd F_z() const { return F_z_; }  ///< d f_z / d z, Eq. 4.43 / 4.54
  Eigen::MatrixXd G_z() const { return G_z_; }  ///< d f_z / d u, Eq. 4.45 / 4.56
  Eigen::MatrixXd H_z() const { return H_z_; }  ///< d h / d z, Eq. 4.46 / 4.57
  Eigen::MatrixXd D_z() const { return D_z_; }  ///< d h / d u
  /// The system-noise input of the state part: G with the locked column zeroed (a stuck
  /// actuator passes no input noise), or G for a sensor hypothesis.
  const Eigen::MatrixXd& Gv() const { return Gv_; }

  FailureParameterKind kind() const { return kind_; }
  int index() const { return index_; }
  int states() const { return static_cast<int>(F_z_.rows()) - 1; }

 private:
  FailureParameterKind kind_;
  int index_;
  Eigen::MatrixXd F_z_, G_z_, H_z_, D_z_, Gv_;
};

/// EKF on a FailureParameterModel, Rupp Eq. 4.17-4.22 (R_vr = 0) with the pseudo-noise of
/// Eq. 4.60: Q_p is added to the parameter block of Sigma_z(t|t) after each data update.
///
/// Jump rule (ours, off by default): a lock-in-place position or a failed sensor's output is
/// piecewise constant; the random walk of Eq. 4.59 models slow drift only. When the sum of the
/// filter's own NIS r^T Q^-1 r over the last `jump_window_steps` data updates exceeds the
/// chi-square bound of p x window degrees of freedom with upper tail `jump_tail`, the
/// parameter is taken to have jumped: `jump_qp` is added to Q_p for that step (the parameter
/// variance of Sigma_z(t|t)), so the next updates absorb the jump, and the window restarts.
class FailureEkf {
 public:
  struct Params {
    Eigen::MatrixXd Rv;         ///< system noise covariance (size of model.Gv() columns)
    Eigen::MatrixXd Rr;         ///< measurement noise covariance, > 0
    Eigen::MatrixXd Sigma10;    ///< n x n initial state error covariance (Eq. 4.61)
    double Sigma30 = 0.1;       ///< initial parameter error variance (Eq. 4.61), > 0
    double Qp = 0.001;          ///< pseudo-noise intensity per step (Eq. 4.60-4.61), >= 0
    Eigen::VectorXd z0;         ///< zhat(0|-1); empty = 0
    int jump_window_steps = 0;  ///< jump rule window [steps]; 0 = off
    double jump_tail = 1e-3;    ///< false-trigger probability of one window test, in (0, 1)
    double jump_qp = 1.0;       ///< added to Q_p on a trigger (normalised variance), > 0
    /// n x n process noise added to the state block of G Rv G' each step (ours: turbulence,
    /// diagnosis/mmae/turbulence_noise.h); empty = none, Rupp's EKF.
    Eigen::MatrixXd Qx;
  };

  FailureEkf(FailureParameterModel model, Params params);

  /// Data update, Eq. 4.17-4.20 and 4.60.
  void update(const Eigen::VectorXd& y, const Eigen::VectorXd& u);
  /// Prediction, Eq. 4.21-4.22. The extracted Eq. 4.21 applies f_z to zhat(t|t-1); as in the
  /// linear case (Eq. 3.16) it is the filtered zhat(t|t) that is propagated.
  void predict(const Eigen::VectorXd& u);

  const FailureParameterModel& model() const { return model_; }
  const Params& params() const { return params_; }
  const Eigen::VectorXd& z_predicted() const { return z_pred_; }
  const Eigen::VectorXd& z_filtered() const { return z_filt_; }
  const Eigen::MatrixXd& Sigma_predicted() const { return S_pred_; }
  const Eigen::MatrixXd& Sigma_filtered() const { return S_filt_; }
  const Eigen::VectorXd& residual() const { return r_; }
  const Eigen::MatrixXd& residual_covariance() const { return Q_; }
  double log_density() const { return log_density_; }               ///< ln f of Eq. 3.31
  double parameter() const { return z_filt_(z_filt_.size() - 1); }  ///< theta(t|t)
  double nis() const { return nis_; }  ///< r^T Q^-1 r of the last data update
  /// The jump rule's bound on the window's NIS sum (infinity when the rule is off).
  double jump_bound() const { return jump_bound_; }
  bool jumped() const { return jumped_; }  ///< the last data update triggered the jump rule
  long jumps() const { return jumps_; }    ///< triggers so far

 private:
  bool jump_test();  // the jump rule on the NIS window, after each data update
  FailureParameterModel model_;
  Params params_;
  Eigen::MatrixXd GvRvGvT_;  // augmented, zero parameter rows (Eq. 4.42 / 4.53)
  Eigen::VectorXd z_pred_, z_filt_, r_;
  Eigen::MatrixXd S_pred_, S_filt_, Q_;
  double log_density_ = 0.0;
  double nis_ = 0.0;
  double jump_bound_;
  std::vector<double> window_;  // the last NIS values, oldest overwritten first
  std::size_t window_next_ = 0, window_count_ = 0;
  bool jumped_ = false;
  long jumps_ = 0;
};

}  // namespace fdisim::diagnosis
