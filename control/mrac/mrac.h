// SPDX-License-Identifier: MIT
// Output-feedback model reference adaptive control of a redundant actuator group with
// lock-in-place failures (Rupp ch. 2, after [GSX-04], [SHA-96b]).
//
//   v0 = theta1^T omega1 + theta2^T omega2 + theta0 y + k r + theta4          (Eq. 2.19)
//   omega1 = a(s)/Lambda(s) v0, omega2 = a(s)/Lambda(s) y, a = [1, s, ..]    (Eq. 2.15)
//   y_m = 1/P_m(s) r                                                          (Eq. 2.9-2.10)
//
// Adaptation, with omega = [omega1; omega2; y; r; 1] and e = y - y_m:
//  - reference model SPR (relative degree one): theta' = -sgn(k_p) Gamma omega e (Lemma 1 on
//    Eq. 2.42 directly, no error extension);
//  - otherwise the extended error (Eq. 2.51, 2.56, 2.57) with L = P_m (Eq. 2.44):
//      zeta = G_m omega, e2 = theta^T zeta - G_m [theta^T omega], eps = e + k1 e2,
//    and the normalised law (Eq. 2.59), m2 = 1 + zeta^T zeta + e2^2:
//      theta' = -sgn(k_p) Gamma zeta eps / m2,  k1' = -gamma e2 eps / m2.
//
// The group (how many actuators, their efficiencies, which ones fail) is unknown to the
// controller: it outputs one common command v0 for the whole group (equal actuation, Fig. 3).
//
// Robust modifications (Ioannou & Sun, Robust Adaptive Control, 1996, ch. 8; all off by
// default, which is the thesis's law):
//  - dead zone: no adaptation while |eps| <= dead_zone (Sec. 8.5.4, the switching form);
//  - sigma-modification (fixed sigma, Sec. 8.5.2): theta' += -sigma Gamma (theta - theta_ref);
//  - projection onto the box [theta_min, theta_max] (Sec. 8.5.3; with a diagonal Gamma the
//    projection of the gradient onto a box is the clamp of each entry after the step), and
//    theta(0) clamped into it.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "control/mrac/polynomial.h"
#include "control/mrac/zoh_filter.h"

namespace fdisim::control::mrac {

enum class AdaptationLaw {
  kAuto,           ///< kSpr when deg P_m == 1, else kExtendedError
  kSpr,            ///< Lemma 1 on the plain matching error (G_m must be SPR)
  kExtendedError,  ///< normalised law of Eq. 2.59 on the extended error
};

class Mrac {
 public:
  struct Params {
    Polynomial Lambda;  ///< monic Hurwitz, degree n - 1 (n: design plant order)
    Polynomial P_m;     ///< monic Hurwitz, degree n* (design plant relative degree)
    /// Initial [theta1; theta2; theta0; k; theta4], length 2n+1 (e.g. the matching theta*).
    Eigen::VectorXd theta_initial;
    Eigen::VectorXd Gamma_diag;  ///< adaptation gains, length 2n+1, each >= 0
    double gamma = 1.0;          ///< gain of the k1 law (Eq. 2.59), >= 0
    /// Initial k1, the estimate of 1/k* (Eq. 2.52); NaN: 1/k of theta_initial.
    double k1_initial = std::numeric_limits<double>::quiet_NaN();
    double sign_kp = 1.0;  ///< sign of the plant's high-frequency gain, +1 or -1
    AdaptationLaw law = AdaptationLaw::kAuto;
    bool adapt = true;  ///< false: fixed theta (the "without adaptation" runs)
    /// No adaptation while |epsilon| <= dead_zone (0: none).
    double dead_zone = 0.0;
    /// sigma-modification leakage (0: none) towards theta_ref (empty: theta_initial).
    double sigma = 0.0;
    Eigen::VectorXd theta_ref;
    /// Projection box, each of length 2n+1 with theta_min <= theta_max; empty: none.
    Eigen::VectorXd theta_min;
    Eigen::VectorXd theta_max;
    /// Static prefilter (Eq. 2.12-2.13 with k_m Zbar_m/Pbar_m = P_m(0)/P_m(s)): the input r
    /// is multiplied by P_m(0) so that y_m follows it with unit DC gain. false: r used as is.
    bool unit_dc_reference = true;
    double dt_s = 0.005;  ///< the fixed step the filters and the law are discretised at
  };

  struct Input {
    double r = 0.0;  ///< reference (e.g. pitch attitude demand, rad)
    double y = 0.0;  ///< measured plant output (e.g. pitch attitude, rad)
  };

  struct Output {
    double v0 = 0.0;        ///< common command of the actuator group (Eq. 2.19)
    Eigen::VectorXd theta;  ///< parameters used for this step's v0 (Eq. 2.38)
    Eigen::VectorXd omega;  ///< regressor (Eq. 2.38)
    double y_m = 0.0;       ///< reference model output
    double e = 0.0;         ///< matching error y - y_m (Eq. 2.42)
    double epsilon = 0.0;   ///< extended error (Eq. 2.51); = e for the SPR law
    double e2 = 0.0;        ///< auxiliary error (Eq. 2.57); 0 for the SPR law
    double k1 = 0.0;        ///< estimate of 1/k* (Eq. 2.52)
    bool valid = true;      ///< false: non-finite input, command held, no state change
  };

  explicit Mrac(Params params);

  /// One step of dt_s: v0 from the current parameters, then the parameters and filters
  /// advance (forward Euler of the adaptation law, ZOH of the filters).
  Output step(const Input& in);

  const Params& params() const { return p_; }
  int design_order() const { return n_; }
  bool uses_extended_error() const { return extended_; }
  const Eigen::VectorXd& theta() const { return theta_; }
  /// Steps at which the projection clamped an entry (diagnostics).
  long projected_steps() const { return projected_steps_; }
  double k1() const { return k1_; }
  double last_command() const { return last_v0_; }
  const ZohFilterBank& asg_v0() const { return asg_v0_; }
  const ZohFilterBank& asg_y() const { return asg_y_; }

  /// Names of signal_values(), for recording: v0, theta_1_0.., theta_2_0.., theta_0, k,
  /// theta_4, y_m, e, epsilon, e2, k1.
  std::vector<std::string> signal_names() const;
  std::vector<double> signal_values(const Output& out) const;

 private:
  Params p_;
  int n_ = 0;
  bool extended_ = false;
  double r_gain_ = 1.0;
  Eigen::VectorXd theta_;
  double k1_ = 0.0;
  double last_v0_ = 0.0;
  long projected_steps_ = 0;
  bool project();           // clamps theta_ into the box; true when it moved an entry
  ZohFilterBank asg_v0_;    // omega1
  ZohFilterBank asg_y_;     // omega2
  ZohFilterBank model_;     // y_m = G_m r
  ZohFilterBank zeta_;      // G_m omega, channel by channel (Eq. 2.56)
  ZohFilterBank model_v0_;  // G_m [theta^T omega] = G_m v0 (Eq. 2.57)
};

}  // namespace fdisim::control::mrac
