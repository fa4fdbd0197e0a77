// SPDX-License-Identifier: MIT
#include "components/sensors_component.h"

#include <stdexcept>

#include "components/msg_convert.h"
#include "components/topics.h"

namespace fdisim::components {

SensorsComponent::SensorsComponent(const plant::SensorSuite::Params& params, int rate_divider)
    : Component("sensors", rate_divider), sensors_(params) {}

void SensorsComponent::connect(runtime::Ports& ports) {
  state_in_ = ports.input<msg::AircraftState>(topics::kAircraftState, runtime::Edge::same_step);
  readings_out_ = ports.output<msg::SensorReadings>(topics::kSensorReadings);
  if (!sensors_.params().extra.empty()) {
    redundant_out_ = ports.output<msg::RedundantSensorReadings>(topics::kRedundantSensorReadings);
  }
  if (!sensors_.params().faults.empty()) {
    fault_truth_out_ = ports.output<msg::SensorFaultTruth>(topics::kSensorFaultTruth);
  }
}

void SensorsComponent::step(std::int64_t k) {
  const msg::AircraftState* state = state_in_.at(k);
  if (!state) throw std::logic_error("sensors: no aircraft_state for step " + std::to_string(k));
  const model::SensorReadings readings = sensors_.step(convert::truth_from_msg(*state));
  convert::to_msg(readings, readings_msg_);
  readings_out_.publish(k, readings_msg_);
  if (!sensors_.params().extra.empty()) {
    convert::to_msg(readings, sensors_.params().extra, redundant_msg_);
    redundant_out_.publish(k, redundant_msg_);
  }
  if (!sensors_.params().faults.empty()) {
    convert::to_msg(sensors_.fault_truth(), fault_truth_msg_);
    fault_truth_out_.publish(k, fault_truth_msg_);
  }
}

}  // namespace fdisim::components
