// SPDX-License-Identifier: MIT
#pragma once

#include <Eigen/Core>

#include "model/aircraft_model.h"
#include "model/linearize.h"
#include "model/trim.h"

namespace fdisim::diagnosis::sfdi {

inline constexpr int kObserverStates = 8;  ///< u v w p q r phi theta
inline constexpr int kOutputs = 9;         ///< SFDI Eq. (5): V alpha beta p q r ax ay az
using ObserverState = Eigen::Matrix<double, kObserverStates, 1>;
using OutputVector = Eigen::Matrix<double, kOutputs, 1>;

/// The diagnoser's nonlinear model f, h of SFDI Eq. (6) with w = 0, on the states the outputs
/// see: (u v w p q r phi theta). Heading and position are held at the trim values: without
/// wind the forces do not depend on them (and they are unobservable from y, so a Kalman
/// design on the 12 states would carry undamped modes).
class ObserverModel {
 public:
  ObserverModel(model::AircraftParams params, const model::TrimPoint& trim);

  const model::AircraftModel& aircraft() const { return model_; }
  const model::TrimPoint& trim() const { return trim_; }
  ObserverState trim_state() const;
  model::ControlState trim_controls() const;

  /// SFDI Eq. (6a) with w = 0 (Eq. 2a-2c).
  ObserverState derivative(const ObserverState& x, const model::ControlState& u) const;
  /// SFDI Eq. (6b)/(5).
  OutputVector output(const ObserverState& x, const model::ControlState& u) const;
  /// x(t + dt) by `substeps` RK4 steps with u held.
  ObserverState propagate(const ObserverState& x, const model::ControlState& u, double dt_s,
                          int substeps) const;
  /// SFDI Eq. (7) at the trim point, inputs: every surface then throttle. Outputs: Eq. (5),
  /// then roll and pitch when attitude_outputs (the attitude aiding of SfdiObserver).
  /// With heading (the heading aiding of SfdiObserver, needs attitude_outputs): psi is a
  /// ninth state and a last output.
  numerics::LinearModel linearize(bool attitude_outputs = false, bool heading = false) const;
  /// d psi / dt of SFDI Eq. (2c) (Euler kinematics) at x [rad/s].
  double heading_rate(const ObserverState& x) const;
  double trim_heading_rad() const { return trim_full_[static_cast<int>(model::EulerState::psi)]; }

 private:
  model::EulerStateVector full_state(const ObserverState& x) const;

  model::AircraftModel model_;
  model::TrimPoint trim_;
  model::EulerStateVector trim_full_;
};

}  // namespace fdisim::diagnosis::sfdi
