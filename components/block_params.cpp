// SPDX-License-Identifier: MIT
#include "components/block_params.h"

#include "components/runtime/digest.h"
#include "control/autopilot_setup.h"
#include "plant/random.h"

namespace fdisim::setup {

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
  for (const config::FaultSpec& f : s.faults) {
    plant::StuckSurfaceFault fault;
    fault.surface = s.aircraft.surface_index(f.surface);
    fault.angle_rad = f.angle_rad;
    fault.start_step = s.step_at_or_after(f.start_ns);
    fault.end_step = f.end_ns == config::kNever ? INT64_MAX : s.step_at_or_after(f.end_ns);
    p.faults.push_back(fault);
  }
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
