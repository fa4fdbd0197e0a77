// SPDX-License-Identifier: MIT
#include "diagnosis/smac_fdi/excitation_generator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fdisim::diagnosis::smac_fdi {

ExcitationGenerator::ExcitationGenerator(const Params& params) : params_(params) {
  if (!(params_.dt_s > 0.0)) throw std::invalid_argument("ExcitationGenerator.dt_s: expected > 0");
  if (!(params_.amplitude_rad >= 0.0) || !std::isfinite(params_.amplitude_rad)) {
    throw std::invalid_argument("ExcitationGenerator.amplitude_rad: expected a finite value >= 0");
  }
  if (!(params_.omega_radps > 0.0) || !std::isfinite(params_.omega_radps)) {
    throw std::invalid_argument("ExcitationGenerator.omega_radps: expected a finite value > 0");
  }
  if (!(params_.qbar_reference_mps >= 0.0) || !std::isfinite(params_.qbar_reference_mps)) {
    throw std::invalid_argument("ExcitationGenerator.qbar_reference_mps: expected >= 0");
  }
  if (!(params_.max_amplitude_scale >= 1.0) || !std::isfinite(params_.max_amplitude_scale)) {
    throw std::invalid_argument("ExcitationGenerator.max_amplitude_scale: expected >= 1");
  }
  for (double w : params_.surface_omega_radps) {
    if (!(w >= 0.0) || !std::isfinite(w)) {
      throw std::invalid_argument(
          "ExcitationGenerator.surface_omega_radps: expected finite values >= 0 (0: omega_radps)");
    }
  }
}

double ExcitationGenerator::omega_of(int surface) const {
  const auto i = static_cast<std::size_t>(surface);
  if (surface < 0 || i >= params_.surface_omega_radps.size()) return params_.omega_radps;
  const double w = params_.surface_omega_radps[i];
  return w > 0.0 ? w : params_.omega_radps;
}

ExcitationGenerator::Output ExcitationGenerator::step(const Input& in) {
  if (in.surface != surface_) {
    surface_ = in.surface;
    n_ = 0;
  }
  Output out;
  out.surface = surface_;
  if (surface_ >= 0) {
    // SMAC-FDI Eq. (14); t from an integer step count.
    const double t_s = static_cast<double>(n_) * params_.dt_s;
    out.phase_rad = omega_of(surface_) * t_s;
    out.amplitude_rad = params_.amplitude_rad;
    if (params_.qbar_reference_mps > 0.0 && in.airspeed_mps > 0.0 &&
        std::isfinite(in.airspeed_mps)) {
      // The same moment as A at V_ref: qbar scales as V^2 (ours; tested).
      const double r = params_.qbar_reference_mps / in.airspeed_mps;
      out.amplitude_rad *= std::clamp(r * r, 1.0, params_.max_amplitude_scale);
    }
    out.excitation_rad = out.amplitude_rad * std::sin(out.phase_rad);
    ++n_;
  }
  return out;
}

}  // namespace fdisim::diagnosis::smac_fdi
