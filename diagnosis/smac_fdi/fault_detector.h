// SPDX-License-Identifier: MIT
#pragma once

#include <array>

#include <Eigen/Core>

#include "fields/field.h"
#include "numerics/low_pass.h"

namespace fdisim::diagnosis::smac_fdi {

/// SMAC-FDI fault detector (Sec. 3.2, Fig. 4): LP1 on each residual, Gamma1 of Eq. (5),
/// LP2 on Gamma1 gives Gamma2, ThereIsaFault = Gamma2 > Gamma2_thresh.
class FaultDetector {
 public:
  struct Params {
    double dt_s = 0.02;                     ///< [s], > 0
    double f1_hz = 0.4;                     ///< LP1 cut-off (Sec. 3.2.2) [Hz]
    double f2_hz = 0.4;                     ///< LP2 cut-off (Sec. 3.2.2) [Hz]
    double gamma2_threshold_radps = 0.025;  ///< Gamma2,thresh (Remark 1) [rad/s], > 0
    /// ThereIsaFault is held low for this long after start while the EKF gain converges from
    /// Sigma_0 = I (not in the paper) [s], >= 0
    double arm_s = 2.0;
    /// Normalised statistic (not in the paper; Remark 1's "current flight conditions" per
    /// axis): Gamma1 = sum_i |LP1(x~_i)| / s_i with s_i the running RMS of LP1(x~_i), never
    /// under norm_floor_radps; Gamma2 = LP2(Gamma1) is then in units of the fault-free spread
    /// (about 2.4 without a fault) and is compared with norm_threshold. Turbulence that
    /// shakes one axis (roll) no longer hides a bias on another (pitch). s_i^2 is a running
    /// mean of min(LP1^2, (norm_clip s_i)^2) with weight max(1/n, 1 - exp(-2 pi f dt)),
    /// f = norm_learn_hz, n the samples learned: a plain average at first, then a slow
    /// forgetting one; learned only while ThereIsaFault is low. The clip keeps a fault's bias,
    /// before it is flagged, from inflating s_i (a robust estimate of the spread).
    bool normalized = false;
    double norm_threshold = 6.0;      ///< [-], > 0
    double norm_floor_radps = 0.004;  ///< lower bound of s_i [rad/s], > 0
    double norm_learn_hz = 0.002;     ///< [Hz], > 0
    double norm_clip = 3.0;           ///< [-], > 0
    /// After arming, a sample is learned only while Gamma2 < this x threshold: a fault whose
    /// Gamma2 hovers under the threshold is not learned as the new normal [-], (0, 1]
    double norm_learn_below = 0.6;
    /// How long the spread is a plain average (weight 1/n) [s], >= 0; 0 = until the forgetting
    /// weight is the larger (1 / (2 pi norm_learn_hz dt) samples: 80 s at 0.002 Hz, 50 Hz).
    /// Not in the paper. A fault that is not yet flagged and whose Gamma2 stays under
    /// norm_learn_below x threshold is learned too; while the average is plain, its samples are
    /// weighted as the fault-free ones before it, so a 30 s fault at 10 s makes up most of the
    /// average and hides itself and the faults after it. With a value (e.g. the arming time)
    /// the average is plain only over that start, then every sample moves s_i at the slow
    /// forgetting rate, the rate at which the flight condition is assumed to change.
    double norm_average_s = 0.0;
    /// Hysteresis (not in the paper): once raised, ThereIsaFault stays up until Gamma2 falls
    /// under this x threshold; 1 = the paper's single threshold. A Gamma2 that decays through
    /// the threshold after a fault's end then does not clear and re-raise it [-], (0, 1]
    double release_fraction = 1.0;

    /// Tried and not adopted (docs/schemes/smac-fdi.md, "Experimental options").
    struct Experimental {
      /// Adaptive Gamma2,thresh (Remark 1, Sec. 3.2.3), 0 = off (the fixed threshold of
      /// Sec. 4): the threshold becomes max(gamma2_threshold_radps, adaptive_gain x level),
      /// level a slow low-pass of Gamma2 updated only while ThereIsaFault is low - an on-line
      /// estimate of the left side of Eq. (12) (the residual the current model uncertainty and
      /// disturbance leave) [-], >= 0. In wind it kept the alarm quiet but detected 6 of 50
      /// faults.
      double adaptive_gain = 0.0;
      double adaptive_f_hz = 0.01;  ///< cut-off of the level filter [Hz], > 0
    };
    Experimental experimental;
  };

  struct Input {
    Eigen::Vector3d residual_radps = Eigen::Vector3d::Zero();  ///< omega~ [rad/s]
  };

  struct Output {
    Eigen::Vector3d lp1_residual_radps = Eigen::Vector3d::Zero();  ///< LP1(p~, q~, r~) [rad/s]
    double gamma1_radps = 0.0;                                     ///< Eq. (5) [rad/s]
    double gamma2_radps = 0.0;                                     ///< LP2(Gamma1) [rad/s]
    bool fault_detected = false;                                   ///< "ThereIsaFault"
    double threshold_radps = 0.0;  ///< Gamma2,thresh in force this step [rad/s]
  };

  explicit FaultDetector(const Params& params);  // validates; throws std::invalid_argument

  Output step(const Input& in);

  const Params& params() const { return params_; }
  const Output& last() const { return last_; }
  /// Gamma2,thresh in force (the fixed value until the first step) [rad/s].
  double threshold_radps() const { return threshold_radps_; }
  /// s_i of the normalised statistic [rad/s] (the floor until learned).
  Eigen::Vector3d spread_radps() const;

 private:
  Params params_;
  std::array<numerics::LowPass, 3> lp1_;
  Eigen::Vector3d var_ = Eigen::Vector3d::Zero();  ///< s_i^2 (normalized) [(rad/s)^2]
  long long learned_ = 0;                          ///< samples in var_
  long long average_steps_ = 0;  ///< steps of the plain average (norm_average_s), 0 = none
  double learn_gain_ = 0.0;
  numerics::LowPass lp2_;
  numerics::LowPass level_;
  double threshold_radps_ = 0.0;
  Output last_;
  long long steps_ = 0;
  long long arm_steps_ = 0;
};

template <class V>
void visit_fields(V& v, FaultDetector::Params& p) {
  using fields::at_least;
  using fields::in_range;
  using fields::positive;
  v.field({"lp1_hz", "Hz", "LP1 cut-off f_1 (Sec. 3.2.2)", positive()}, p.f1_hz);
  v.field({"lp2_hz", "Hz", "LP2 cut-off f_2 (Sec. 3.2.2)", positive()}, p.f2_hz);
  v.field(
      {"arm_s", "s", "ThereIsaFault held low this long after start (EKF convergence)", at_least(0)},
      p.arm_s);
  v.field({"normalized", "", "Gamma1 from each axis' residual over its running RMS"}, p.normalized);
  v.field({"norm_threshold", "", "the threshold of the normalised Gamma2", positive()},
          p.norm_threshold);
  v.field({"norm_floor_radps", "rad/s", "lower bound of the running RMS", positive()},
          p.norm_floor_radps);
  v.field({"norm_learn_hz", "Hz", "forgetting rate of the running RMS", positive()},
          p.norm_learn_hz);
  v.field({"norm_clip", "", "samples clipped at this x RMS before they are learned", positive()},
          p.norm_clip);
  v.field({"norm_learn_below", "", "learn only while Gamma2 < this x threshold", positive()},
          p.norm_learn_below);
  v.field({"norm_average_s", "s", "plain average of the RMS this long; 0: until forgetting wins",
           at_least(0)},
          p.norm_average_s);
  v.field({"release_fraction", "",
           "ThereIsaFault clears below this x threshold; 1: the paper's single threshold",
           in_range(0.0, 1.0)},
          p.release_fraction);
}

/// The detector's options of the kind's `experimental` group (smac_fdi_config.h).
template <class V>
void visit_fields(V& v, FaultDetector::Params::Experimental& e) {
  v.field({"adaptive_threshold_gain", "",
           "adaptive Gamma2,thresh: max(threshold, gain x fault-free level); 0: off",
           fields::at_least(0)},
          e.adaptive_gain);
  v.field({"adaptive_threshold_hz", "Hz", "cut-off of the adaptive threshold's level filter",
           fields::positive()},
          e.adaptive_f_hz);
}

}  // namespace fdisim::diagnosis::smac_fdi
