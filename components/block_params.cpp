// SPDX-License-Identifier: MIT
#include "components/block_params.h"

#include <stdexcept>
#include <string>

#include "components/runtime/digest.h"
#include "control/autopilot_setup.h"
#include "plant/random.h"

namespace fdisim::setup {
namespace {

// The reader has checked kind, to and waveform against these names.
plant::SurfaceFaultKind fault_kind(const std::string& kind) {
  using K = plant::SurfaceFaultKind;
  if (kind == "stuck") return K::stuck;
  if (kind == "lock_in_place") return K::lock_in_place;
  if (kind == "floating") return K::floating;
  if (kind == "hard_over") return K::hard_over;
  if (kind == "loss_of_effectiveness") return K::loss_of_effectiveness;
  if (kind == "oscillating") return K::oscillating;
  throw std::invalid_argument("fault kind '" + kind + "' is not known to the plant");
}

plant::SurfaceFault surface_fault(const config::Scenario& s, const config::FaultSpec& f) {
  plant::SurfaceFault fault;
  fault.surface = s.aircraft.surface_index(f.surface);
  fault.kind = fault_kind(f.kind);
  fault.angle_rad = f.angle_rad;
  fault.to = f.to == "min" ? plant::HardOverLimit::min : plant::HardOverLimit::max;
  fault.factor = fault.kind == plant::SurfaceFaultKind::loss_of_effectiveness ? f.factor : 1.0;
  fault.waveform = f.waveform == "sine" ? plant::Waveform::sine : plant::Waveform::square;
  fault.amplitude_rad = f.amplitude_rad;
  fault.period_ns = f.period_ns;
  fault.offset_rad = f.offset_rad;
  // Seconds became ns once in the reader; ns become steps once here.
  fault.start_step = s.step_at_or_after(f.start_ns);
  fault.end_step = f.end_ns == config::kNever ? INT64_MAX : s.step_at_or_after(f.end_ns);
  return fault;
}

}  // namespace

plant::TrimPoint trim_for(const config::Scenario& s) {
  const plant::AircraftModel model(s.aircraft);
  return plant::trim_straight_and_level(model, s.trim);
}

plant::AircraftPlant::Params plant_params(const config::Scenario& s, const plant::TrimPoint& trim) {
  plant::AircraftPlant::Params p;
  p.aircraft = s.aircraft;
  p.dt_ns = s.dt_ns;
  p.substeps = s.plant.substeps;
  p.initial_state = trim.state;
  p.initial_deflection_rad = trim.deflection_rad;
  p.initial_throttle = trim.throttle;
  for (const config::FaultSpec& f : s.faults) p.faults.push_back(surface_fault(s, f));
  return p;
}

plant::SensorSuite::Params sensor_params(const config::Scenario& s) {
  plant::SensorSuite::Params p;
  p.noise_enabled = s.sensors.noise;
  p.noise = s.sensors.sigma;
  p.seed = plant::derive_seed(s.seed, "sensors");
  return p;
}

control::Autopilot::Params autopilot_params(const config::Scenario& s,
                                            const plant::TrimPoint& trim) {
  const double dt_s = static_cast<double>(s.dt_ns * s.autopilot.rate_divider) * 1e-9;
  return control::autopilot_params_at_trim(s.aircraft, trim, s.autopilot.reference, dt_s);
}

std::uint64_t run_id_for(const config::Scenario& s) { return runtime::fnv1a64(config::to_yaml(s)); }

}  // namespace fdisim::setup
