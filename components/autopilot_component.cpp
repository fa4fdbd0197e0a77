// SPDX-License-Identifier: MIT
#include "components/autopilot_component.h"

#include <stdexcept>

#include "components/msg_convert.h"
#include "components/topics.h"

namespace fdisim::components {

namespace {

std::vector<std::string> source_names(const std::optional<AutopilotComponent::Reconfiguration>& r) {
  std::vector<std::string> names;
  if (r) {
    for (const auto& source : r->sources) names.push_back(source.name);
  }
  return names;
}

}  // namespace

AutopilotComponent::AutopilotComponent(control::Autopilot::Params params, int rate_divider,
                                       std::optional<Reconfiguration> reconfiguration)
    : Component(declaration(rate_divider, source_names(reconfiguration))),
      autopilot_(std::move(params)),
      reconfigure_(reconfiguration.has_value()),
      reconfiguration_(reconfiguration ? std::move(*reconfiguration) : Reconfiguration{}) {
  for (const control::AllocatedSurface& s : autopilot_.params().surfaces) {
    limits_.min_rad.push_back(s.min_rad);
    limits_.max_rad.push_back(s.max_rad);
  }
}

runtime::ComponentDecl AutopilotComponent::declaration(
    int rate_divider, const std::vector<std::string>& reconfigure_from) {
  runtime::ComponentDecl d{"autopilot", rate_divider};
  d.input<msg::SensorReadings>(topics::kSensorReadings, runtime::Edge::same_step);
  d.output<msg::ActuatorCommands>(topics::kActuatorCommands);
  for (const std::string& source : reconfigure_from) {
    // Previous step: the diagnosers read actuator_commands of the previous step, so a
    // same-step edge here would close an algebraic loop.
    d.input<msg::Diagnosis>(topics::diagnosis(source), runtime::Edge::previous_step,
                            runtime::Need::optional, runtime::Use::while_active);
  }
  return d;
}

void AutopilotComponent::connect(runtime::Ports& ports) {
  readings_in_ = ports.input<msg::SensorReadings>(topics::kSensorReadings);
  commands_out_ = ports.output<msg::ActuatorCommands>(topics::kActuatorCommands);
  diagnoses_in_.clear();
  for (const Reconfiguration::Source& source : reconfiguration_.sources) {
    diagnoses_in_.push_back(ports.input<msg::Diagnosis>(topics::diagnosis(source.name)));
  }
}

control::Autopilot::SurfaceMask AutopilotComponent::availability(std::int64_t k) const {
  control::Autopilot::SurfaceMask mask = control::Autopilot::kAllSurfaces;
  for (std::size_t i = 0; i < diagnoses_in_.size(); ++i) {
    const msg::Diagnosis* d = diagnoses_in_[i].at(k);
    if (!d) continue;
    const Reconfiguration::Source& source = reconfiguration_.sources[i];
    const runtime::Membership* m = reconfiguration_.membership;
    if (m && m->active_at(static_cast<std::int64_t>(d->header().step())) != source.name) continue;
    const int target = d->isolated_target();
    if (target < 0 || target >= static_cast<int>(source.target_surface.size())) continue;
    const int surface = source.target_surface[static_cast<std::size_t>(target)];
    if (surface >= 0 && surface < 32) mask &= ~(control::Autopilot::SurfaceMask{1} << surface);
  }
  return mask;
}

void AutopilotComponent::step(std::int64_t k) {
  const msg::SensorReadings* readings = readings_in_.at(k);
  if (!readings) {
    throw std::logic_error("autopilot: no sensor_readings for step " + std::to_string(k));
  }
  available_ = reconfigure_ ? availability(k) : control::Autopilot::kAllSurfaces;
  convert::to_msg(autopilot_.step(convert::measurement_from_msg(*readings), available_),
                  commands_msg_);
  require_sound(name(), k, topics::kActuatorCommands, first_invalid_field(commands_msg_, limits_));
  commands_out_.publish(k, commands_msg_);
}

}  // namespace fdisim::components
