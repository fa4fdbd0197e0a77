// SPDX-License-Identifier: MIT
#pragma once

// SFDI observer of Ariola, Mattei, Notaro, Corraro, Sollazzo, "An SFDI observer-based scheme
// for a general aviation aircraft" (AMCS 2015): one extended observer on the nominal nonlinear
// model, augmented with an integrator per output (Eq. 9; Eq. 8 without them as the KF
// variant), a constant steady-state Kalman gain designed on the model linearised at trim
// (Eq. 7), and the decision making of Sec. 5.1 (10-point moving average, weights of Eq. 10,
// threshold 1, five consecutive samples).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "diagnosis/sfdi/decision.h"
#include "diagnosis/sfdi/observer_gain.h"
#include "diagnosis/sfdi/observer_model.h"
#include "diagnosis/sfdi/residual_baseline.h"
#include "model/sensor_readings.h"
#include "model/wind_model.h"

namespace fdisim::diagnosis::sfdi {

/// Gain design defaults for the SMAC-FDI aircraft and the sensor noise of SMAC-FDI Table 1
/// (model::SensorNoise defaults), for an observer step dt_s. The integrator random walk of
/// output i is sigma_i sqrt(dt) / T_i, which gives the bias estimate a time constant of about
/// T_i when the other states are well known.
/// samples_averaged: the observer sees the mean of that many independent sensor samples per
/// step (Decimator), so its measurement noise is sigma / sqrt(samples_averaged).
/// attitude_aiding: two more measurement rows (roll, pitch; AHRS noise), no integrators.
/// heading_aiding (needs attitude_aiding): psi a ninth state, the AHRS yaw a last row.
GainDesign default_gain_design(double dt_s, int samples_averaged = 1, bool attitude_aiding = false,
                               bool heading_aiding = false);

/// y_m of SFDI Eq. (5) from one step of sensor readings: (V alpha beta p q r ax ay az).
OutputVector measured_outputs(const model::SensorReadings& readings);

/// The whole diagnoser, stepped at its own dt.
///
/// Step (a discrete steady-state EKF with constant gain, the sampled form of Eq. 9):
///   x_hat^-  = x_hat_{k-1} propagated by the nominal model over dt with u_k held    (9a)
///   e_k      = y_m,k - (h(x_hat^-, u_k) + y_I,k-1)                                 (9c, 9e)
///   x_hat_k  = x_hat^- + K1 e_k,  y_I,k = y_I,k-1 + K2 e_k                         (9a, 9b, 9d)
/// (K = minus the paper's K: the paper's correction multiplies y_hat + y_I - y_m.)
/// KF variant (Eq. 8): no y_I; the residual is y_hat - y_m = -e_k.
/// Attitude aiding (deviation, Params::attitude_aiding): the innovation also holds
/// (roll, pitch)_m - (phi, theta)^-, rows without integrators.
/// The residual r_k (y_I or y_hat - y_m) goes through the decision logic.
class SfdiObserver {
 public:
  struct Params {
    model::AircraftParams aircraft;  ///< the nominal aircraft
    /// Relative error on the diagnoser's stability and control derivatives (its model copy).
    double model_uncertainty = 0.0;
    model::TrimRequest trim;  ///< where the model is linearised and the observer starts
    double dt_s = 0.1;        ///< SFDI Sec. 5.1: 0.1 s
    int substeps = 2;         ///< RK4 steps per dt for the model propagation
    ObserverVariant variant = ObserverVariant::kfi;
    GainDesign gain;  ///< empty vectors: default_gain_design(dt_s)
    /// Turbulence the gain is designed for, as process noise (turbulence_noise.h; the
    /// wingspan is the aircraft's). Light MIL-F-8785C turbulence by default; disabled: none.
    model::DrydenParams design_turbulence = light_turbulence();
    /// Deviation from Eq. (5): roll and pitch of the AHRS are measured outputs too (without
    /// integrators, not isolated). Without them a roll error and an r bias form a nearly
    /// unobservable pair (the model's steady turn; spiral mode near zero) that turbulence
    /// drives until the estimate diverges. The gain must then be designed with them
    /// (default_gain_design(..., true)).
    bool attitude_aiding = true;
    /// Deviation from Eq. (5), on top of attitude_aiding: the AHRS yaw is a measured output
    /// too, with psi as a ninth observer state (no integrator, not isolated). Without it an
    /// r-gyro bias is partly absorbed by the r state (large turbulence process noise) and
    /// reaches the r integrator slowly. The gain must be designed with it
    /// (default_gain_design(..., true, true)).
    bool heading_aiding = false;
    SfdiWeights weights;
    int moving_average_window = 10;  ///< SFDI Sec. 5.1
    double threshold = 1.0;
    int consecutive = 5;
    bool latch = true;
    int release_samples = 5;  ///< DecisionLogic::Params::release_samples
    /// Ours (issue 21): the decision judges the moving average less its fault-free offset
    /// (ResidualBaseline, time constant this many steps, started after baseline_start_steps,
    /// held during an alarm); 0: off (the paper).
    double baseline_tau_steps = 0.0;
    int baseline_start_steps = 20;
    double baseline_max_weighted = 0.8;     ///< ResidualBaseline::Params::max_weighted
    bool isolate_largest_exceeding = true;  ///< DecisionLogic::Params (phase 4 rule)
    /// Observer steps before the decision logic is armed: the start-up transient (observer
    /// started at the diagnoser's own trim) is neither tuned on nor judged.
    int warmup_steps = 100;
  };

  struct Input {
    OutputVector y_m = OutputVector::Zero();  ///< measured outputs, Eq. (5)
    /// Measured surface deflections [rad] and throttle [-] over the step just ended (their
    /// mean over (t_{k-1}, t_k] when decimated, else the sample at t_k); the model is
    /// propagated over that interval with them held.
    model::SurfaceVector deflection_rad;
    double throttle = 0.0;
    /// Measured roll and pitch [rad] (AHRS), used when Params::attitude_aiding.
    Eigen::Vector2d attitude_rad = Eigen::Vector2d::Zero();
    /// Measured heading (AHRS yaw) [rad], used when Params::heading_aiding.
    double heading_rad = 0.0;
  };

  struct Output {
    std::int64_t steps = 0;
    bool valid = true;  ///< false when this step's input was unusable (state held)
    /// The estimate left the range the constant gain was designed for (roll or pitch beyond
    /// about 69 deg, or not finite); latched, every later step is invalid. A large lateral
    /// fault (ay, beta) can cause it after it has been detected.
    bool diverged = false;
    bool fault_detected = false;
    int isolated = -1;                             ///< channel in y order, -1 none
    OutputVector y_hat = OutputVector::Zero();     ///< h(x_hat^-, u_k)
    OutputVector residual = OutputVector::Zero();  ///< y_I (KFI) or y_hat - y_m (KF)
    /// Moving average of residual (less its baseline with Params::baseline_tau_steps > 0)
    OutputVector filtered = OutputVector::Zero();
    OutputVector weighted = OutputVector::Zero();  ///< L_i * filtered
  };

  /// MIL-F-8785C light low-altitude turbulence (W20 = 7.7 m/s), enabled.
  static model::DrydenParams light_turbulence();

  explicit SfdiObserver(Params params);  // validates, trims, linearises, designs the gain

  const Output& step(const Input& in);

  /// Names of the signals, in the order of values(): y_hat.*, residual.*, filtered.*,
  /// weighted.* per channel, then fault_detected, isolated, valid, diverged.
  std::vector<std::string> signal_names() const;
  std::vector<double> values() const;
  /// Channel names in y order (V alpha beta p q r ax ay az).
  static std::vector<std::string> channel_names();

  const Params& params() const { return params_; }
  const ObserverModel& model() const { return model_; }
  const ObserverGain& gain() const { return gain_; }
  /// The gain design actually used (params().gain plus the design turbulence).
  const GainDesign& gain_design() const { return design_; }
  const ObserverState& state_estimate() const { return x_hat_; }
  /// Heading estimate [rad] (propagated always, corrected only with heading_aiding).
  double heading_estimate_rad() const { return psi_hat_; }
  const OutputVector& integrators() const { return x_I_; }
  const Output& output() const { return out_; }

 private:
  Params params_;
  ObserverModel model_;
  GainDesign design_;
  ObserverGain gain_;
  ResidualAverage average_;
  DecisionLogic decision_;
  std::optional<ResidualBaseline> baseline_;
  ObserverState x_hat_;
  double psi_hat_ = 0.0;
  OutputVector x_I_ = OutputVector::Zero();
  Output out_;
};

}  // namespace fdisim::diagnosis::sfdi
