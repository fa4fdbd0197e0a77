// SPDX-License-Identifier: MIT
#include "diagnosis/smac_fdi/smac_fdi_setup.h"
#include "numerics/units.h"

#include <stdexcept>
#include <string>

namespace fdisim::diagnosis::smac_fdi {
namespace {

using fdisim::numerics::kPi;

double axis_effectiveness(const model::SurfaceParams& s, int axis) {
  return axis == 0 ? s.dCl : (axis == 1 ? s.dCm : s.dCn);
}

}  // namespace

int group_axis(const std::string& group) {
  if (group == "aileron") return 0;
  if (group == "elevator") return 1;
  if (group == "rudder") return 2;
  throw std::invalid_argument("SmacFdi: surface group '" + group +
                              "': expected aileron, elevator or rudder");
}

SmacFdi::Params smac_fdi_params(const model::AircraftParams& aircraft,
                                const ControllerTuning& tuning) {
  SmacFdi::Params p;
  p.dt_s = 0.02;  // Sec. 4: 50 Hz
  p.residual.model.aircraft = aircraft;
  p.residual.model.torque_factor = 0.75;  // Sec. 4: torques reduced by 25%
  p.health.f3_hz = tuning.f3_hz;
  p.residual.air_filter_hz = tuning.air_filter_hz;
  p.residual.beta_from_accel = tuning.beta_from_accel;
  p.detector.gamma2_threshold_radps = tuning.gamma2_threshold_radps;
  p.isolator.axis_threshold_radps = tuning.axis_threshold_radps;
  const int n = static_cast<int>(aircraft.surfaces.size());
  for (int i = 0; i < n; ++i) {
    const model::SurfaceParams& s = aircraft.surfaces[static_cast<std::size_t>(i)];
    const int axis = group_axis(s.group);
    const GroupTuning& g =
        axis == 0 ? tuning.aileron : (axis == 1 ? tuning.elevator : tuning.rudder);
    ActuatorHealthEvaluator::Channel c;
    c.lambda_steps = g.lambda_steps;
    c.weights = model::SurfaceVector::Zero(n);
    c.weights[i] = 1.0;
    const double own = axis_effectiveness(s, axis);
    if (tuning.signal == AheSignal::group_equivalent && own != 0.0) {
      for (int j = 0; j < n; ++j) {
        const model::SurfaceParams& o = aircraft.surfaces[static_cast<std::size_t>(j)];
        if (j != i && o.group == s.group) c.weights[j] = axis_effectiveness(o, axis) / own;
      }
    }
    c.weights *= g.signal_gain;
    c.f3_hz = g.f3_hz;
    c.detector = g.ahe_detector;
    p.health.channels.push_back(c);
    p.isolator.surfaces.push_back({axis, g.lambda_threshold_rad, g.test_s});
    if (g.excitation_frequency_hz > 0.0) {
      p.excitation.surface_omega_radps.resize(static_cast<std::size_t>(n), 0.0);
      p.excitation.surface_omega_radps[static_cast<std::size_t>(i)] =
          2.0 * kPi * g.excitation_frequency_hz;
    }
  }
  return p;
}

}  // namespace fdisim::diagnosis::smac_fdi
