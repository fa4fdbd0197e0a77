// SPDX-License-Identifier: MIT
#pragma once

#include "components/runtime/component.h"
#include "control/autopilot.h"
#include "fdisim_msgs.h"

namespace fdisim::components {

/// The autopilot. Consumes sensor_readings (same step). Produces actuator_commands.
class AutopilotComponent final : public runtime::Component {
 public:
  AutopilotComponent(control::Autopilot::Params params, int rate_divider = 1);

  void connect(runtime::Ports& ports) override;
  void step(std::int64_t k) override;

 private:
  runtime::Input<msg::SensorReadings> readings_in_;
  runtime::Output<msg::ActuatorCommands> commands_out_;

  control::Autopilot autopilot_;
  msg::ActuatorCommands commands_msg_;
};

}  // namespace fdisim::components
