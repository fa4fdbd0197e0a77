// SPDX-License-Identifier: MIT
#include "components/sensors_component.h"

#include <stdexcept>

#include "components/msg_convert.h"
#include "components/sample_checks.h"
#include "components/topics.h"

namespace fdisim::components {

SensorsComponent::SensorsComponent(const plant::SensorSuite::Params& params, int rate_divider)
    : Component(declaration(params, rate_divider)), sensors_(params) {}

runtime::ComponentDecl SensorsComponent::declaration(const plant::SensorSuite::Params& params,
                                                     int rate_divider) {
  runtime::ComponentDecl d{"sensors", rate_divider};
  d.input<msg::AircraftState>(topics::kAircraftState, runtime::Edge::same_step);
  d.output<msg::SensorReadings>(topics::kSensorReadings);
  if (!params.extra.empty())
    d.output<msg::RedundantSensorReadings>(topics::kRedundantSensorReadings);
  if (!params.faults.empty()) d.output<msg::SensorFaultTruth>(topics::kSensorFaultTruth);
  return d;
}

void SensorsComponent::connect(runtime::Ports& ports) {
  state_in_ = ports.input<msg::AircraftState>(topics::kAircraftState);
  readings_out_ = ports.output<msg::SensorReadings>(topics::kSensorReadings);
  redundant_out_ =
      ports.output_if_declared<msg::RedundantSensorReadings>(topics::kRedundantSensorReadings);
  fault_truth_out_ = ports.output_if_declared<msg::SensorFaultTruth>(topics::kSensorFaultTruth);
}

void SensorsComponent::step(std::int64_t k) {
  const msg::AircraftState* state = state_in_.at(k);
  if (!state) throw std::logic_error("sensors: no aircraft_state for step " + std::to_string(k));
  const model::SensorReadings readings = sensors_.step(convert::truth_from_msg(*state));
  convert::to_msg(readings, readings_msg_);
  require_sound(name(), k, topics::kSensorReadings, first_invalid_field(readings_msg_));
  readings_out_.publish(k, readings_msg_);
  if (redundant_out_.connected()) {
    convert::to_msg(readings, sensors_.params().extra, redundant_msg_);
    require_sound(name(), k, topics::kRedundantSensorReadings, first_invalid_field(redundant_msg_));
    redundant_out_.publish(k, redundant_msg_);
  }
  if (fault_truth_out_.connected()) {
    convert::to_msg(sensors_.fault_truth(), fault_truth_msg_);
    fault_truth_out_.publish(k, fault_truth_msg_);
  }
}

}  // namespace fdisim::components
