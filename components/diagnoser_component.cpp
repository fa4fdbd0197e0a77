// SPDX-License-Identifier: MIT
#include "components/diagnoser_component.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "components/sample_checks.h"
#include "components/topics.h"

namespace fdisim::components {
namespace {

constexpr std::size_t kMaxSignals = 48;  // msg::Diagnosis::signals

template <class Array>
Eigen::Vector3d vec3(const Array& a) {
  return {a[0], a[1], a[2]};
}

void fill_sensors(const msg::SensorReadings& r, diagnosis::Observation& o) {
  o.gyro_B_radps = vec3(r.gyro_B_radps());
  o.accel_B_mps2 = vec3(r.accel_B_mps2());
  o.airspeed_mps = r.airspeed_mps();
  o.alpha_rad = r.alpha_rad();
  o.beta_rad = r.beta_rad();
  o.euler_rad = vec3(r.euler_rad());
  o.altitude_m = r.altitude_m();
}

// The inputs of a diagnoser, in one fixed order, with the edges it reads them over; `only`
// (an external diagnoser's `inputs:`) keeps those, all required. The built-in one needs only
// sensor_readings.
void declare_inputs(runtime::ComponentDecl& d, const std::vector<std::string>* only) {
  using runtime::Edge;
  using runtime::Need;
  auto wanted = [&](const char* topic) {
    return !only || std::find(only->begin(), only->end(), topic) != only->end();
  };
  const Need optional = only ? Need::required : Need::optional;
  if (wanted(topics::kSensorReadings)) {
    d.input<msg::SensorReadings>(topics::kSensorReadings, Edge::same_step);
  }
  if (wanted(topics::kRedundantSensorReadings)) {
    d.input<msg::RedundantSensorReadings>(topics::kRedundantSensorReadings, Edge::same_step,
                                          optional);
  }
  if (wanted(topics::kActuatorCommands)) {
    d.input<msg::ActuatorCommands>(topics::kActuatorCommands, Edge::previous_step, optional);
  }
  if (wanted(topics::kSurfaceDeflections)) {
    d.input<msg::SurfaceDeflections>(topics::kSurfaceDeflections, Edge::same_step, optional);
  }
}

}  // namespace

DiagnoserComponent::DiagnoserComponent(std::string name, int rate_divider, std::int64_t base_dt_ns,
                                       std::unique_ptr<diagnosis::Diagnoser> diagnoser,
                                       bool excites)
    : Component(declaration(name, rate_divider, excites)),
      diagnoser_(std::move(diagnoser)),
      excites_(excites),
      dt_ns_(base_dt_ns) {
  if (diagnoser_->signal_names().size() > kMaxSignals) {
    throw std::invalid_argument(
        "diagnoser '" + this->name() + "': " + std::to_string(diagnoser_->signal_names().size()) +
        " signals, at most " + std::to_string(kMaxSignals) + " fit a sample");
  }
}

runtime::ComponentDecl DiagnoserComponent::declaration(const std::string& name, int rate_divider,
                                                       bool excites) {
  runtime::ComponentDecl d{name, rate_divider};
  declare_inputs(d, nullptr);
  d.output<msg::Diagnosis>(topics::diagnosis(name));
  if (excites) d.output<msg::Excitation>(topics::excitation(name));
  return d;
}

runtime::ComponentDecl DiagnoserComponent::external_declaration(
    const std::string& name, int rate_divider, const std::vector<std::string>& inputs) {
  runtime::ComponentDecl d{name, rate_divider};
  declare_inputs(d, &inputs);
  d.output<msg::Diagnosis>(topics::diagnosis(name));
  return d;
}

void DiagnoserComponent::connect(runtime::Ports& ports) {
  readings_in_ = ports.input<msg::SensorReadings>(topics::kSensorReadings);
  redundant_in_ = ports.input<msg::RedundantSensorReadings>(topics::kRedundantSensorReadings);
  commands_in_ = ports.input<msg::ActuatorCommands>(topics::kActuatorCommands);
  surfaces_in_ = ports.input<msg::SurfaceDeflections>(topics::kSurfaceDeflections);
  diagnosis_out_ = ports.output<msg::Diagnosis>(topics::diagnosis(name()));
  excitation_out_ = ports.output_if_declared<msg::Excitation>(topics::excitation(name()));
}

void DiagnoserComponent::rejoin(std::int64_t k) {
  if (!factory_) {
    throw std::logic_error(name() + ": rejoins at step " + std::to_string(k) +
                           " but has no factory");
  }
  diagnoser_ = factory_();
}

void DiagnoserComponent::step(std::int64_t k) {
  const msg::SensorReadings* readings = readings_in_.at(k);
  if (!readings)
    throw std::logic_error(name() + ": no sensor_readings for step " + std::to_string(k));
  diagnosis::Observation& o = observation_;
  o.step = k;
  // Exact for any k: the header's step times the base period, not an accumulated sum.
  o.t_s = static_cast<double>(k) * 1e-9 * static_cast<double>(dt_ns_);
  fill_sensors(*readings, o);
  o.redundant_count = 0;
  if (const msg::RedundantSensorReadings* r = redundant_in_.at(k)) {
    o.redundant_count = std::min<int>(r->count(), diagnosis::kMaxRedundantSensors);
    for (int i = 0; i < o.redundant_count; ++i)
      o.redundant[static_cast<std::size_t>(i)] = r->value()[static_cast<std::size_t>(i)];
  }
  const msg::ActuatorCommands* c = commands_in_.at(k);
  o.has_commands = c != nullptr;
  if (c) {
    const int n =
        components::checked_count(c->count(), c->command_rad().size(), "actuator_commands");
    o.command_rad.resize(n);
    for (int i = 0; i < n; ++i) o.command_rad[i] = c->command_rad()[static_cast<std::size_t>(i)];
    o.throttle_cmd = c->throttle_cmd();
  }
  const msg::SurfaceDeflections* d = surfaces_in_.at(k);
  o.has_deflections = d != nullptr;
  if (d) {
    const int n =
        components::checked_count(d->count(), d->deflection_rad().size(), "surface_deflections");
    o.deflection_rad.resize(n);
    for (int i = 0; i < n; ++i)
      o.deflection_rad[i] = d->deflection_rad()[static_cast<std::size_t>(i)];
    o.throttle = d->throttle();
  }

  verdict_.signals.assign(diagnoser_->signal_names().size(), 0.0);
  const auto t0 = std::chrono::steady_clock::now();
  diagnoser_->step(o, verdict_);
  step_wall_ns_ +=
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t0)
          .count();
  ++steps_run_;

  diagnosis_msg_.fault_detected(verdict_.fault_detected);
  diagnosis_msg_.isolated_target(static_cast<std::int16_t>(verdict_.isolated));
  diagnosis_msg_.under_test(static_cast<std::int16_t>(verdict_.under_test));
  const std::size_t n = std::min(verdict_.signals.size(), kMaxSignals);
  diagnosis_msg_.signal_count(static_cast<std::uint16_t>(n));
  for (std::size_t i = 0; i < kMaxSignals; ++i) {
    diagnosis_msg_.signals()[i] = i < n ? verdict_.signals[i] : 0.0;
  }
  require_sound(
      name(), k, topics::diagnosis(name()),
      first_invalid_field(diagnosis_msg_, static_cast<int>(diagnoser_->target_names().size()),
                          diagnoser_->signal_names()));
  diagnosis_out_.publish(k, diagnosis_msg_);
  if (excites_) {
    excitation_msg_.surface(static_cast<std::int16_t>(verdict_.excite_surface));
    excitation_msg_.value_rad(verdict_.excite_surface >= 0 ? verdict_.excitation_rad : 0.0);
    excitation_out_.publish(k, excitation_msg_);
  }
}

}  // namespace fdisim::components
