// SPDX-License-Identifier: MIT
#include "components/autopilot_component.h"

#include <stdexcept>

#include "components/msg_convert.h"
#include "components/topics.h"

namespace fdisim::components {

AutopilotComponent::AutopilotComponent(control::Autopilot::Params params, int rate_divider)
    : Component("autopilot", rate_divider), autopilot_(std::move(params)) {}

void AutopilotComponent::connect(runtime::Ports& ports) {
  readings_in_ = ports.input<msg::SensorReadings>(topics::kSensorReadings, runtime::Edge::same_step);
  commands_out_ = ports.output<msg::ActuatorCommands>(topics::kActuatorCommands);
}

void AutopilotComponent::step(std::int64_t k) {
  const msg::SensorReadings* readings = readings_in_.at(k);
  if (!readings) {
    throw std::logic_error("autopilot: no sensor_readings for step " + std::to_string(k));
  }
  convert::to_msg(autopilot_.step(convert::measurement_from_msg(*readings)), commands_msg_);
  commands_out_.publish(k, commands_msg_);
}

}  // namespace fdisim::components
