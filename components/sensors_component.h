// SPDX-License-Identifier: MIT
#pragma once

#include "components/runtime/component.h"
#include "fdisim_msgs.h"
#include "plant/sensor_suite.h"

namespace fdisim::components {

/// The sensor suite. Consumes aircraft_state (same step). Produces sensor_readings.
class SensorsComponent final : public runtime::Component {
 public:
  SensorsComponent(const plant::SensorSuite::Params& params, int rate_divider = 1);

  void connect(runtime::Ports& ports) override;
  void step(std::int64_t k) override;

 private:
  runtime::Input<msg::AircraftState> state_in_;
  runtime::Output<msg::SensorReadings> readings_out_;

  plant::SensorSuite sensors_;
  msg::SensorReadings readings_msg_;
};

}  // namespace fdisim::components
