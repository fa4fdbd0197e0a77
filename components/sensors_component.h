// SPDX-License-Identifier: MIT
#pragma once

#include "fdisim_msgs.h"
#include "plant/sensor_suite.h"
#include "runtime/component.h"

namespace fdisim::components {

/// The sensor suite. Consumes aircraft_state (same step). Produces sensor_readings; and
/// redundant_sensor_readings when it has redundant sensors, sensor_fault_truth when it has
/// sensor faults (not declared otherwise, so that a plain run's fingerprint is unchanged).
class SensorsComponent final : public runtime::Component {
 public:
  SensorsComponent(const plant::SensorSuite::Params& params, int rate_divider = 1);

  /// Its ports, from the suite's Params alone (the constructor declares the same).
  static runtime::ComponentDecl declaration(const plant::SensorSuite::Params& params,
                                            int rate_divider);

  void connect(runtime::Ports& ports) override;
  void step(std::int64_t k) override;

 private:
  runtime::Input<msg::AircraftState> state_in_;
  runtime::Output<msg::SensorReadings> readings_out_;
  runtime::Output<msg::RedundantSensorReadings> redundant_out_;
  runtime::Output<msg::SensorFaultTruth> fault_truth_out_;

  plant::SensorSuite sensors_;
  msg::SensorReadings readings_msg_;
  msg::RedundantSensorReadings redundant_msg_;
  msg::SensorFaultTruth fault_truth_msg_;
};

}  // namespace fdisim::components
