// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "diagnosis/mmae/declaration.h"
#include "diagnosis/mmae/failure_ekf.h"
#include "diagnosis/mmae/hypothesis_probabilities.h"
#include "diagnosis/mmae/scaled_model.h"
#include "diagnosis/mmae/turbulence_noise.h"
#include "numerics/kalman_filter.h"

namespace fdisim::diagnosis {

/// Extended multiple model adaptive estimation, Rupp ch. 4: the MMAE bank (ch. 3) whose
/// failure hypotheses are EKFs with the failure parameter in the state: the locked position of
/// an actuator (Eq. 4.38-4.47) or the output of a failed sensor (Eq. 4.48-4.58), each with the
/// pseudo-noise of Eq. 4.60 (Q_p per hypothesis) and the parameters of Eq. 4.61. The
/// no-failure hypothesis stays a Kalman filter (Eq. 3.12-3.17). Probabilities, floor,
/// declaration and the weighted estimate as in Mmae.
class Emmae {
 public:
  struct Monitored {
    int index = 0;      ///< model input (actuator) or output (sensor) index
    double Qp = 0.001;  ///< pseudo-noise intensity, normalised units per step (Eq. 4.60-4.61)
  };

  struct Params {
    numerics::LinearModel model;  ///< physical units, with operating point
    Normalization normalization;  ///< empty = identity
    std::vector<Monitored> actuators;
    std::vector<Monitored> sensors;
    double ts_s = 0.005;
    double sigma10 = 1.0;  ///< Sigma_10 = sigma10 I_n, Rupp Eq. 4.61 (normalised)
    double sigma30 = 0.1;  ///< Sigma_30, Rupp Eq. 4.61 (normalised)
    double rv = 0.001;     ///< Rv = rv I_m, Rupp Eq. 4.61
    double rr = 1.0;       ///< Rr = rr I_p, Rupp Eq. 4.61
    /// Non-empty: Rr = diag(rr_diag) instead (normalised, one entry > 0 per output).
    Eigen::VectorXd rr_diag;
    double p_floor = 0.001;
    double p_initial_failure = 0.001;
    /// Ours (issue 22): ln f of every failure hypothesis is lowered by this times ts_s each
    /// step, the drift of a CUSUM test (Page 1954): a failure hypothesis must explain the data
    /// better than no failure by this many nats per second, so that one that explains it only
    /// as well (a surface locked where it is held) does not random-walk up from the floor. 0:
    /// Rupp's Eq. 3.30.
    double evidence_margin_per_s = 0.0;
    /// Turbulence in the filters' model (ours, issue 22; turbulence_noise()): added to every
    /// filter's process and measurement noise. Empty matrices: none, as in Rupp.
    TurbulenceNoise turbulence;
    /// The jump rule of FailureEkf, the same for every failure EKF (ours; 0 = off, Rupp's
    /// EKF): window [steps], false-trigger probability per test, Q_p added on a trigger.
    int jump_window_steps = 0;
    double jump_tail = 1e-3;
    double jump_qp = 1.0;
    DeclarationParams declaration;
  };

  struct Input {
    Eigen::VectorXd u;  ///< physical, model.input_names order
    Eigen::VectorXd y;  ///< physical, model.output_names order
  };

  struct Output {
    bool valid = false;
    Eigen::VectorXd probabilities;  ///< per hypothesis_names()
    int declared = -1;              ///< index into hypothesis_names(), -1 none
    bool fault_detected = false;
    Eigen::VectorXd x_hat;  ///< Rupp Eq. 3.1, physical absolute
    /// Per hypothesis: the estimated locked actuator position [input unit] or failed sensor
    /// output [output unit], physical absolute; NaN for no failure.
    Eigen::VectorXd parameter;
    /// Per hypothesis: the normalised innovation squared r^T Q^-1 r of Eq. 3.31 (about the
    /// number of outputs for a filter that matches the data).
    Eigen::VectorXd nis;
  };

  explicit Emmae(Params params);

  Output step(const Input& in);

  const std::vector<std::string>& hypothesis_names() const { return names_; }
  /// p:<hypothesis>..., param:<failure hypothesis>... (none for no failure), xhat:<state>...,
  /// declared, fault_detected, nis:<hypothesis>...
  std::vector<std::string> signal_names() const { return signal_names(params_); }
  /// The same from the params alone (no filter designed).
  static std::vector<std::string> signal_names(const Params& params);
  static std::vector<std::string> hypothesis_names(const Params& params);
  Eigen::VectorXd signals(const Output& out) const;

  const Params& params() const { return params_; }
  const ScaledModel& scaled_model() const { return model_; }
  const numerics::KalmanFilter& no_failure_filter() const { return nf_; }
  /// EKF of failure hypothesis k (1 .. hypotheses-1).
  const FailureEkf& ekf(int k) const { return ekfs_.at(static_cast<std::size_t>(k - 1)); }

 private:
  Params params_;
  ScaledModel model_;
  std::vector<std::string> names_;
  numerics::KalmanFilter nf_;
  std::vector<FailureEkf> ekfs_;
  HypothesisProbabilities probabilities_;
  Declaration declaration_;
  Output last_;
};

}  // namespace fdisim::diagnosis
