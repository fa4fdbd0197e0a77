// SPDX-License-Identifier: MIT
#pragma once

#include "control/autopilot.h"
#include "fdisim_msgs.h"
#include "model/wind_model.h"
#include "plant/aircraft_plant.h"
#include "plant/fault_events.h"
#include "plant/sensor_suite.h"

// Between algorithm value types and topic samples. Headers are stamped by Output::publish.
namespace fdisim::convert {

void to_msg(const plant::AircraftPlant::Output& truth, msg::AircraftState& out);
void to_msg(const plant::AircraftPlant::Output& truth, msg::SurfaceDeflections& out);
void to_msg(const plant::AircraftPlant::Output& truth, int active_faults, msg::FaultTruth& out);
void to_msg(const model::SensorReadings& readings, msg::SensorReadings& out);
void to_msg(const control::Autopilot::Output& command, msg::ActuatorCommands& out);
/// The redundant sensors of a set of readings; channels from the suite's Params::extra.
void to_msg(const model::SensorReadings& readings, const std::vector<plant::ExtraSensor>& extra,
            msg::RedundantSensorReadings& out);
void to_msg(const plant::SensorFaultTruth& truth, msg::SensorFaultTruth& out);
void to_msg(const std::vector<plant::FaultEvent>& events, msg::FaultEvents& out);
void to_msg(const model::WindSample& wind, msg::Wind& out);

/// The truth a sensor suite needs, rebuilt from the plant's AircraftState sample.
plant::AircraftPlant::Output truth_from_msg(const msg::AircraftState& state);
control::AutopilotMeasurement measurement_from_msg(const msg::SensorReadings& readings);
/// Throws std::invalid_argument for a count beyond the sample's array (only a forged or corrupt
/// sample has one: every member checks its own outputs before it publishes them).
plant::AircraftPlant::Input plant_input_from_msg(const msg::ActuatorCommands& command);

}  // namespace fdisim::convert
