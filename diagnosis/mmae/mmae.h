// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "diagnosis/mmae/declaration.h"
#include "diagnosis/mmae/hypothesis.h"
#include "diagnosis/mmae/hypothesis_probabilities.h"
#include "diagnosis/mmae/scaled_model.h"
#include "diagnosis/mmae/turbulence_noise.h"
#include "numerics/kalman_filter.h"

namespace fdisim::diagnosis {

/// Multiple model adaptive estimation, Rupp ch. 3: a bank of Kalman filters (Eq. 3.12-3.17),
/// one per hypothesis (no failure, hard failure of each monitored actuator and sensor,
/// Sec. 3.4), built from a LinearModel discretised by Euler (Eq. 3.36-3.37) in normalised
/// coordinates (App. A.9), hypothesis probabilities by Eq. 3.30-3.31 with a lower limit, and
/// the probability-weighted state estimate of Eq. 3.1.
///
/// With dual_failures, the hierarchical bank of Sec. 3.6 (Fig. 29): level 0 runs the single
/// failures; once a single failure s is declared (DeclarationParams) level 1 comes on line:
/// no failure, s, and every dual failure containing s, the duals starting from s's estimate;
/// if level 1 confirms no failure, the bank backs out to level 0. Hypotheses off line report
/// probability 0.
///
/// Step at t_s with u(t) and y(t) in physical absolute units: data update of every filter
/// with y(t), probabilities, declaration, then prediction with u(t).
class Mmae {
 public:
  struct Params {
    numerics::LinearModel model;           ///< physical units, with operating point
    Normalization normalization;           ///< empty = identity
    std::vector<int> monitored_actuators;  ///< model input indices
    std::vector<int> monitored_sensors;    ///< model output indices
    double ts_s = 0.005;                   ///< Rupp Sec. 3.5
    double sigma0 = 1.0;                   ///< Sigma0 = sigma0 I_n, Rupp Eq. 3.38 (normalised)
    double rv = 0.01;                      ///< Rv = rv I_m, Rupp Eq. 3.38 (normalised)
    double rr = 1.0;                       ///< Rr = rr I_p, Rupp Eq. 3.38 (normalised)
    /// Non-empty: Rr = diag(rr_diag) instead (normalised, one entry > 0 per output).
    Eigen::VectorXd rr_diag;
    double p_floor = 0.001;            ///< lower limit, Rupp Sec. 3.5
    double p_initial_failure = 0.001;  ///< Rupp Eq. 3.39
    /// Ours (issue 22): ln f of every failure hypothesis is lowered by this times ts_s each
    /// step, the drift of a CUSUM test (Page 1954): a failure hypothesis must explain the data
    /// better than no failure by this many nats per second, so that one that explains it only
    /// as well (a surface locked where it is held) does not random-walk up from the floor. 0:
    /// Rupp's Eq. 3.30.
    double evidence_margin_per_s = 0.0;
    /// Turbulence in the filters' model (ours, issue 22; turbulence_noise()): added to every
    /// filter's process and measurement noise. Empty matrices: none, as in Rupp.
    TurbulenceNoise turbulence;
    DeclarationParams declaration;
    bool dual_failures = false;  ///< hierarchical bank of Sec. 3.6
  };

  struct Input {
    Eigen::VectorXd u;  ///< inputs u(t), model.input_names order, physical
    Eigen::VectorXd y;  ///< measurements y(t), model.output_names order, physical
  };

  struct Output {
    bool valid = false;             ///< false: input of wrong size or not finite, step skipped
    Eigen::VectorXd probabilities;  ///< per hypothesis_names(); 0 off line
    int declared = -1;              ///< index into hypothesis_names(), -1 none
    bool fault_detected = false;
    Eigen::VectorXd x_hat;  ///< Rupp Eq. 3.1 from xhat_k(t|t), physical absolute
    int level = 0;          ///< hierarchical level (0 unless dual_failures)
  };

  explicit Mmae(Params params);

  Output step(const Input& in);

  const std::vector<std::string>& hypothesis_names() const { return names_; }
  const std::vector<Hypothesis>& hypotheses() const { return hypotheses_; }
  /// p:<hypothesis>..., xhat:<state>..., declared, fault_detected, level
  std::vector<std::string> signal_names() const { return signal_names(params_); }
  /// The same from the params alone (no filter designed).
  static std::vector<std::string> signal_names(const Params& params);
  static std::vector<std::string> hypothesis_names(const Params& params);
  Eigen::VectorXd signals(const Output& out) const;

  const Params& params() const { return params_; }
  const ScaledModel& scaled_model() const { return model_; }
  /// The filter of hypothesis k, or nullptr while it is off line.
  const numerics::KalmanFilter* filter(int k) const;
  int level() const { return level_; }
  int filters_on_line() const { return static_cast<int>(active_.size()); }

 private:
  numerics::KalmanFilter make_filter(int k) const;
  void enter_level_1(int single);
  void back_out();
  Eigen::VectorXd initial_p_on(const std::vector<int>& active, int favoured) const;

  Params params_;
  ScaledModel model_;
  std::vector<Hypothesis> hypotheses_;
  std::vector<std::string> names_;
  std::vector<std::optional<numerics::KalmanFilter>> filters_;
  std::vector<int> active_;  // indices into hypotheses_, ascending; active_[0] = 0 (no failure)
  std::optional<HypothesisProbabilities> probabilities_;  // over active_
  Declaration declaration_;
  int level_ = 0;
  int level_1_root_ = -1;
  Output last_;
};

}  // namespace fdisim::diagnosis
