// SPDX-License-Identifier: MIT
#pragma once

#include <array>

#include <Eigen/Core>

#include "diagnosis/smac_fdi/turn_rate_model.h"
#include "numerics/low_pass.h"

namespace fdisim::diagnosis::smac_fdi {

/// SMAC-FDI residual generator (Sec. 3.1): a 3-state EKF on omega = (p, q, r) with H = I3.
/// Its useful output is the innovation omega~_k = y_k - x_(k|k-1) (Sec. 3.1).
///
/// One step k, Sec. 3.1.1 items 1-5:
///   omega~ = y - x-;  L = S- (S- + Rv)^-1;  x+ = x- + L omega~;  S+ = (I - L) S-;
///   F = df/domega at (x+, air_k) (Sec. 3.1.2);  phi = I + F Ts;  R_w,k of Eq. (4);
///   S-(k+1) = phi S+ phi^T + R_w,k;  x-(k+1) = x+ + f(x+, u_k) Ts  (Eq. 1).
/// u_k are the surface deflections commanded over [t_k, t_k+1] (the model "receives the same
/// actuator commands as the real aircraft": autopilot command plus any excitation).
class ResidualGenerator {
 public:
  struct Params {
    TurnRateModel::Params model;
    double dt_s = 0.02;                                        ///< Ts [s], > 0 (50 Hz, Sec. 4)
    Eigen::Vector3d Rv_diag = Eigen::Vector3d::Constant(0.1);  ///< Sec. 3.1.4 [(rad/s)^2]
    Eigen::Vector3d Rw_diag = Eigen::Vector3d::Constant(2.0);  ///< Sec. 3.1.4
    Eigen::Vector3d x0 = Eigen::Vector3d::Zero();              ///< x_(0|-1) [rad/s]
    Eigen::Matrix3d P0 = Eigen::Matrix3d::Identity();          ///< Sigma_(0|-1)
    /// First-order low-pass on the measured V_T, alpha, beta before the model [Hz]; 0 passes
    /// them through (the paper). Not in the paper: with Table 1's vane noise (0.049 rad) fed
    /// straight in, C_Nbeta and C_Lbeta turn it into a residual that alone nearly reaches
    /// Gamma2,thresh (see the README of this folder).
    double air_filter_hz = 0.0;
    /// Sideslip for the model from the lateral specific force instead of the vane (not in the
    /// paper): beta = (m a_y / (qbar S) - C_Y,rest) / C_Ybeta with qbar from the (filtered)
    /// airspeed and C_Y,rest the side-force terms other than beta (constant, surfaces). With
    /// Table 1's vane (0.049 rad) beta is the largest noise of the yaw axis, the axis of the
    /// rudder fault; a 0.1 m/s^2 accelerometer gives about 0.007 rad. The air filter applies
    /// to the result. Needs C_Ybeta != 0.
    bool beta_from_accel = false;
  };

  struct Input {
    Eigen::Vector3d gyro_B_radps = Eigen::Vector3d::Zero();  ///< y_k = measured p, q, r
    AirInput air;                                            ///< measured V_T, alpha, beta
    model::SurfaceVector deflection_cmd_rad;                 ///< u_k, one per surface [rad]
    /// Measured specific force (used only with beta_from_accel) [m/s^2]
    Eigen::Vector3d accel_B_mps2 = Eigen::Vector3d::Zero();
  };

  struct Output {
    Eigen::Vector3d residual_radps = Eigen::Vector3d::Zero();  ///< omega~_k [rad/s]
    Eigen::Vector3d estimate_radps = Eigen::Vector3d::Zero();  ///< x_(k|k) [rad/s]
    bool valid = true;  ///< false: a non-finite input; the filter held its state
  };

  struct State {
    Eigen::Vector3d x_pred = Eigen::Vector3d::Zero();      ///< x_(k+1|k)
    Eigen::Matrix3d P_pred = Eigen::Matrix3d::Identity();  ///< Sigma_(k+1|k)
    Eigen::Matrix3d gain = Eigen::Matrix3d::Zero();        ///< L_k
    Eigen::Matrix3d F = Eigen::Matrix3d::Zero();           ///< F(k)
    Eigen::Matrix3d Rwk = Eigen::Matrix3d::Zero();         ///< R_w,k
    AirInput air_filtered;                                 ///< what the model used at the last step
    long long rejected_steps = 0;
  };

  explicit ResidualGenerator(Params params);  // validates; throws std::invalid_argument

  Output step(const Input& in);

  const Params& params() const { return params_; }
  const State& state() const { return state_; }
  const TurnRateModel& model() const { return model_; }

 private:
  double beta_from_accel(double airspeed_mps, const Input& in) const;

  Params params_;
  TurnRateModel model_;
  State state_;
  std::array<numerics::LowPass, 3> air_lp_;
  bool air_seeded_ = false;
};

}  // namespace fdisim::diagnosis::smac_fdi
