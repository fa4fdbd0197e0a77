// SPDX-License-Identifier: MIT
// The linear-model experiment of Rupp Fig. 7: the pitch model of Eq. 2.63 with three elevators
// (efficiencies in B), all commanded by the MRAC's v0 (equal actuation, Fig. 3), elevators
// locking in place (Eq. 2.2: frozen at their position at the failure step). The plant is
// discretised exactly (ZOH) at the controller's step, which is how the coordinator holds a
// command over one step.
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

#include "control/mrac/mrac.h"
#include "control/mrac/rupp_pitch_model.h"
#include "control/mrac/state_space.h"
#include "numerics/discretize.h"

namespace fdisim::testing {

struct LockFailure {
  int elevator = 0;       ///< 0-based
  std::int64_t step = 0;  ///< first step at which it no longer follows its command
  /// Stuck position (rad, deviation from trim); NaN: where it is at the failure step.
  double position_rad = std::numeric_limits<double>::quiet_NaN();
};

struct PitchTrace {
  std::vector<double> t_s, r, y, y_m, v0, k;
  std::vector<Eigen::VectorXd> theta;
  /// max |y - y_m| over steps whose time lies in [from_s, to_s).
  double max_abs_error(double from_s, double to_s) const {
    double m = 0.0;
    for (std::size_t i = 0; i < t_s.size(); ++i) {
      if (t_s[i] >= from_s && t_s[i] < to_s) m = std::max(m, std::abs(y[i] - y_m[i]));
    }
    return m;
  }
};

/// Runs `steps` steps of dt; reference(k) gives r at step k.
inline PitchTrace run_linear_pitch(control::mrac::Mrac& mrac, std::int64_t steps,
                                   const std::function<double(std::int64_t)>& reference,
                                   const std::vector<LockFailure>& failures) {
  using namespace control::mrac;
  const RuppPitchModel model = rupp_pitch_model();
  const double dt = mrac.params().dt_s;
  const numerics::DiscreteModel d = numerics::zoh_discretize(model.A, model.B, dt);
  Eigen::Vector4d x = Eigen::Vector4d::Zero();
  Eigen::Vector3d u = Eigen::Vector3d::Zero();  // elevator positions (deviation from trim)
  bool locked[3] = {false, false, false};
  PitchTrace tr;
  for (std::int64_t k = 0; k <= steps; ++k) {
    for (const LockFailure& f : failures) {
      if (k != f.step) continue;
      locked[f.elevator] = true;
      if (!std::isnan(f.position_rad)) u(f.elevator) = f.position_rad;  // else: where it is
    }
    const double y = model.C * x;
    const Mrac::Output out = mrac.step({reference(k), y});
    for (int j = 0; j < 3; ++j) {
      if (!locked[j]) u(j) = out.v0;
    }
    tr.t_s.push_back(static_cast<double>(k) * dt);
    tr.r.push_back(reference(k));
    tr.y.push_back(y);
    tr.y_m.push_back(out.y_m);
    tr.v0.push_back(out.v0);
    tr.theta.push_back(out.theta);
    x = d.Phi * x + d.Gamma * u;
  }
  return tr;
}

}  // namespace fdisim::testing
