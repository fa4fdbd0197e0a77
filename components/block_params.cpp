// SPDX-License-Identifier: MIT
#include "components/block_params.h"

#include <stdexcept>
#include <string>

#include "control/autopilot_setup.h"
#include "numerics/random.h"
#include "runtime/digest.h"

namespace fdisim::setup {
namespace {

plant::SurfaceFault surface_fault(const config::Scenario& s, const config::FaultSpec& f) {
  plant::SurfaceFault fault = f.surface_fault;  // the kind and its parameters
  fault.surface = s.aircraft.surface_index(f.surface);
  // Seconds became ns once in the reader; ns become steps once here.
  fault.start_step = s.step_at_or_after(f.start_ns);
  fault.end_step = f.end_ns == config::kNever ? INT64_MAX : s.step_at_or_after(f.end_ns);
  return fault;
}

std::vector<plant::ExtraSensor> extra_sensors(const config::Scenario& s) {
  std::vector<plant::ExtraSensor> extra;
  for (const config::ExtraSensorSpec& e : s.sensors.extra) {
    plant::ExtraSensor x;
    x.name = e.name;
    const int channel = plant::sensor_index({}, e.channel);
    if (channel < 0) throw std::invalid_argument("unknown sensor channel '" + e.channel + "'");
    x.channel = static_cast<model::SensorChannel>(channel);
    x.sigma = e.sigma;
    x.seed = numerics::derive_seed(s.seed, "sensors/" + e.name);
    extra.push_back(x);
  }
  return extra;
}

int sensor_of(const config::Scenario& s, const config::FaultSpec& f) {
  const int sensor = plant::sensor_index(extra_sensors(s), f.sensor);
  if (sensor < 0) throw std::invalid_argument("unknown sensor '" + f.sensor + "'");
  return sensor;
}

plant::SensorFault sensor_fault(const config::Scenario& s, const config::FaultSpec& f) {
  plant::SensorFault fault = f.sensor_fault;  // the kind and its parameters
  fault.sensor = sensor_of(s, f);
  fault.start_step = s.step_at_or_after(f.start_ns);
  fault.end_step = f.end_ns == config::kNever ? INT64_MAX : s.step_at_or_after(f.end_ns);
  return fault;
}

}  // namespace

model::WindParams wind_params(const config::Scenario& s) {
  const config::WindConfig& w = s.wind;
  model::WindParams p;
  p.constant_N_mps = w.constant_N_mps;
  p.dryden.enabled = w.dryden.has_value();
  if (w.dryden) {
    const config::DrydenSpec& d = *w.dryden;
    p.dryden.explicit_intensity = d.sigma_mps.has_value();
    if (d.wind_speed_20ft_mps) p.dryden.wind_speed_20ft_mps = *d.wind_speed_20ft_mps;
    if (d.sigma_mps) p.dryden.sigma_mps = *d.sigma_mps;
    if (d.scale_length_m) p.dryden.scale_length_m = *d.scale_length_m;
  }
  p.dryden.wingspan_m = s.aircraft.span_m;
  for (const config::GustSpec& g : w.gusts) {
    model::GustParams gust;
    gust.amplitude_mps = g.amplitude_mps;
    gust.length_m = g.length_m;
    // WindModel converts back with llround(start_s 1e9): exact for times below 10^6 s.
    gust.start_s = static_cast<double>(g.start_ns) * 1e-9;
    gust.frame = g.frame == "ned" ? model::GustFrame::kNed : model::GustFrame::kBody;
    gust.shape =
        g.shape == "full_cosine" ? model::GustShape::kFullCosine : model::GustShape::kRampHold;
    p.gusts.push_back(gust);
  }
  p.dt_ns = s.dt_ns;
  p.seed = numerics::derive_seed(s.seed, "wind");
  return p;
}

model::TrimPoint trim_for(const config::Scenario& s) {
  const model::AircraftModel model(s.aircraft);
  return model::trim_straight_and_level(model, s.trim);
}

plant::AircraftPlant::Params plant_params(const config::Scenario& s, const model::TrimPoint& trim) {
  plant::AircraftPlant::Params p;
  p.aircraft = s.aircraft;
  p.dt_ns = s.dt_ns;
  p.substeps = s.plant.substeps;
  p.initial_state = trim.state;
  p.initial_deflection_rad = trim.deflection_rad;
  p.initial_throttle = trim.throttle;
  for (const config::FaultSpec& f : s.faults) {
    if (!f.is_sensor_fault()) p.faults.push_back(surface_fault(s, f));
  }
  if (s.wind.enabled) {
    p.wind = wind_params(s);
    // Trimmed in the air mass: the forces depend on the air-relative velocity only, so the
    // still-air trim moved with a uniform constant wind is an exact trim (the aircraft
    // crabs; a vertical wind carries it up or down). Turbulence and gusts are not trimmed.
    p.initial_state.velocity_B_mps +=
        p.initial_state.q_NB.normalized().conjugate() * s.wind.constant_N_mps;
  }
  return p;
}

plant::SensorSuite::Params sensor_params(const config::Scenario& s) {
  plant::SensorSuite::Params p;
  p.noise_enabled = s.sensors.noise;
  p.noise = s.sensors.sigma;
  p.seed = numerics::derive_seed(s.seed, "sensors");
  p.dt_ns = s.dt_ns;
  p.extra = extra_sensors(s);
  for (const config::FaultSpec& f : s.faults) {
    if (f.is_sensor_fault()) p.faults.push_back(sensor_fault(s, f));
  }
  p.fault_seed = numerics::derive_seed(s.seed, "sensors/faults");
  return p;
}

plant::FaultEventSchedule::Params fault_schedule_params(const config::Scenario& s) {
  plant::FaultEventSchedule::Params p;
  for (std::size_t i = 0; i < s.faults.size(); ++i) {
    const config::FaultSpec& f = s.faults[i];
    plant::FaultWindow w;
    w.index = static_cast<int>(i);
    if (f.is_sensor_fault()) {
      const plant::SensorFault fault = sensor_fault(s, f);
      w.target = plant::FaultTarget::sensor;
      w.target_index = fault.sensor;
      w.kind = static_cast<std::uint8_t>(fault.kind);
      w.start_step = fault.start_step;
      w.end_step = fault.end_step;
    } else {
      const plant::SurfaceFault fault = surface_fault(s, f);
      w.target = plant::FaultTarget::surface;
      w.target_index = fault.surface;
      w.kind = static_cast<std::uint8_t>(fault.kind);
      w.start_step = fault.start_step;
      w.end_step = fault.end_step;
    }
    p.windows.push_back(w);
  }
  return p;
}

control::Autopilot::Params autopilot_params(const config::Scenario& s,
                                            const model::TrimPoint& trim) {
  const double dt_s = static_cast<double>(s.dt_ns * s.autopilot.rate_divider) * 1e-9;
  control::Autopilot::Params p =
      control::autopilot_params_at_trim(s.aircraft, trim, s.autopilot.reference, dt_s);
  p.gains = s.autopilot.gains;
  return p;
}

// Without the diagnoser changes: the live changes of a launched run are written into its
// resolved scenario, and its replay must stamp the same run id on every sample (the digests
// hash it), so a schedule of changes never enters the id.
std::uint64_t run_id_for(const config::Scenario& s) {
  if (s.diagnoser_changes.empty()) return runtime::fnv1a64(config::to_yaml(s));
  config::Scenario without = s;
  without.diagnoser_changes.clear();
  return runtime::fnv1a64(config::to_yaml(without));
}

}  // namespace fdisim::setup
