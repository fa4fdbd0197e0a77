// SPDX-License-Identifier: MIT
#pragma once

// SMAC-FDI: single-model active fault detection and isolation.
// G. J. J. Ducard, "SMAC-FDI: a single model active fault detection and isolation system for
// unmanned aircraft", Int. J. Appl. Math. Comput. Sci. 25(1), 2015 (../shared/papers/smac-fdi.txt).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "diagnosis/smac_fdi/actuator_health_evaluator.h"
#include "diagnosis/smac_fdi/excitation_generator.h"
#include "diagnosis/smac_fdi/fault_detector.h"
#include "diagnosis/smac_fdi/fault_isolator.h"
#include "diagnosis/smac_fdi/lock_in_health_evaluator.h"
#include "diagnosis/smac_fdi/residual_generator.h"
#include "diagnosis/smac_fdi/response_test.h"

namespace fdisim::diagnosis::smac_fdi {

/// The whole diagnoser (Fig. 3) as one block stepped at its own rate (Sec. 4: 50 Hz).
/// Order within step k: the isolator decides on the detector's and the AHE's outputs of step
/// k-1 (one diagnoser step of reaction time); the ESG gives delta_s(k) on the surface under
/// test; the AHE takes delta_c(k) and delta_s(k); the EKF takes y_k and predicts with
/// u_k = delta_c(k) + delta_s(k), what the actuators are sent until the next diagnoser step;
/// the detector takes the residual. The caller adds `excitation_rad` to the commands it sends
/// to the actuators until the next step.
class SmacFdi {
 public:
  /// Every sub-block's dt_s is overwritten by `dt_s`; the AHE and the isolator must have one
  /// entry per aircraft surface. Build a consistent set with smac_fdi_params() (smac_fdi_setup.h).
  struct Params {
    double dt_s = 0.02;  ///< diagnoser step [s], > 0
    ResidualGenerator::Params residual;
    FaultDetector::Params detector;
    ExcitationGenerator::Params excitation;
    ActuatorHealthEvaluator::Params health;
    FaultIsolator::Params isolator;
    /// Option (not in the paper): the isolator decides on the lock-in evaluator's verdict
    /// (lock_in_health_evaluator.h) instead of Lambda; sets isolator.use_verdict. The AHE
    /// still runs and is reported.
    bool use_lock_in = false;
    LockInHealthEvaluator::Params lock_in;
    /// Option (not in the paper; the `robust` preset): the isolator decides on the rate-response
    /// test (response_test.h); sets isolator.use_response. Excludes use_lock_in.
    bool use_response = false;
    ResponseTest::Params response;
    /// What the response test demodulates: the gyro's rate of the axis, or the measured
    /// attitude angle (roll, pitch, yaw; Table 1's attitude noise at omega is below the
    /// gyro's divided by omega: 0.005 rad against 0.08 / 2 pi).
    bool response_attitude = false;
  };

  struct Input {
    Eigen::Vector3d gyro_B_radps = Eigen::Vector3d::Zero();  ///< measured p, q, r [rad/s]
    AirInput air;                                            ///< measured V_T, alpha, beta
    model::SurfaceVector command_rad;  ///< delta_c, flight-controller commands [rad]
    /// Measured specific force [m/s^2] (the model's sideslip with beta_from_accel)
    Eigen::Vector3d accel_B_mps2 = Eigen::Vector3d::Zero();
    /// Measured roll, pitch, yaw [rad] (the response test with response_signal attitude)
    Eigen::Vector3d euler_rad = Eigen::Vector3d::Zero();
  };

  struct Output {
    bool fault_detected = false;  ///< ThereIsaFault (Gamma2 > threshold)
    int isolated_surface = -1;    ///< declared faulty, -1 none
    int surface_under_test = -1;  ///< excited surface, -1 none
    FaultIsolator::Mode mode = FaultIsolator::Mode::idle;
    double gamma1_radps = 0.0;                                     ///< Eq. (5) [rad/s]
    double gamma2_radps = 0.0;                                     ///< LP2(Gamma1) [rad/s]
    Eigen::Vector3d residual_radps = Eigen::Vector3d::Zero();      ///< p~, q~, r~ [rad/s]
    Eigen::Vector3d lp1_residual_radps = Eigen::Vector3d::Zero();  ///< LP1 of them [rad/s]
    model::SurfaceVector lambda_rad;                               ///< Lambda_i, Eq. (17) [rad]
    double excitation_value_rad = 0.0;      ///< delta_s(k) on surface_under_test [rad]
    model::SurfaceVector excitation_rad;    ///< the same per surface: add to the commands [rad]
    LockInHealthEvaluator::Output lock_in;  ///< (use_lock_in only)
    ResponseTest::Output response;          ///< (use_response only)
    bool valid = true;  ///< false: a non-finite or mis-sized input this step (state held)
  };

  explicit SmacFdi(Params params);  // validates; throws std::invalid_argument

  Output step(const Input& in);

  const Params& params() const { return params_; }
  int surface_count() const { return n_; }
  const ResidualGenerator& residual_generator() const { return residual_; }
  const FaultDetector& detector() const { return detector_; }
  const ActuatorHealthEvaluator& health_evaluator() const { return health_; }
  const FaultIsolator& isolator() const { return isolator_; }
  const LockInHealthEvaluator& lock_in() const { return lock_in_; }
  /// A g of the response test: the open-loop rate amplitude the model expects of an
  /// excitation of amplitude `amplitude_rad` at `omega_radps` on `surface` [rad/s].
  double expected_response_radps(int surface, double amplitude_rad, double omega_radps,
                                 const Eigen::Vector3d& gyro_B_radps, const AirInput& air) const;
  const Output& last() const { return last_; }

  /// Names (with units) of the values signal_values() returns, in the same order.
  std::vector<std::string> signal_names() const;
  std::vector<double> signal_values(const Output& out) const;

 private:
  static Params with_dt(Params p);
  LockInHealthEvaluator::Output step_lock_in(const Eigen::Vector3d& gyro_B_radps, int surface);

  Params params_;
  int n_ = 0;
  ResidualGenerator residual_;
  FaultDetector detector_;
  ExcitationGenerator excitation_;
  ActuatorHealthEvaluator health_;
  FaultIsolator isolator_;
  LockInHealthEvaluator lock_in_;
  ResponseTest response_;
  int response_surface_ = -1;  ///< the surface the response windows hold, -1 none
  Eigen::Vector3d attitude_ = Eigen::Vector3d::Zero();  ///< euler_rad, yaw unwrapped
  Eigen::Vector3d previous_euler_ = Eigen::Vector3d::Zero();
  bool has_euler_ = false;
  Output last_;
  // The previous step's measured rates, model air data and deflections sent (the lock-in's
  // one-step equation error); has_previous_ false until one valid step.
  Eigen::Vector3d previous_gyro_ = Eigen::Vector3d::Zero();
  AirInput previous_air_;
  model::SurfaceVector previous_u_;
  bool has_previous_ = false;
  std::vector<std::vector<int>> partners_;  ///< per surface, the others on its axis (group)
};

}  // namespace fdisim::diagnosis::smac_fdi
