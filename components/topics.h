// SPDX-License-Identifier: MIT
#pragma once

#include <string>

// Every topic name, in one place. Types are in idl/fdisim_msgs.idl and idl/fdisim_diagnosis.idl.
// These are the dataflow's names (scenarios' `inputs:`, messages); on the DDS bus each is
// prefixed "rt/fdisim/" (dds::wire_topic, docs/PROTOCOL.md section 2). Every name keeps to the
// DDS 1.4 topic-name grammar (letters, digits, '_', '/'), so any DDS vendor can create it.
namespace fdisim::topics {

inline constexpr const char* kAircraftState = "aircraft_state";  // msg::AircraftState, plant
inline constexpr const char* kSurfaceDeflections =
    "surface_deflections";                                         // msg::SurfaceDeflections, plant
inline constexpr const char* kFaultTruth = "fault_truth";          // msg::FaultTruth, plant
inline constexpr const char* kSensorReadings = "sensor_readings";  // msg::SensorReadings, sensors
inline constexpr const char* kActuatorCommands =
    "actuator_commands";  // msg::ActuatorCommands, autopilot
// Declared only when the scenario has what they carry (so a plain scenario keeps its fingerprint):
inline constexpr const char* kRedundantSensorReadings =
    "redundant_sensor_readings";  // msg::RedundantSensorReadings, sensors
inline constexpr const char* kSensorFaultTruth =
    "sensor_fault_truth";                                    // msg::SensorFaultTruth, sensors
inline constexpr const char* kFaultEvents = "fault_events";  // msg::FaultEvents, plant
inline constexpr const char* kWind = "wind";                 // msg::Wind, plant
inline constexpr const char* kMracCommands =
    "mrac_commands";  // msg::ActuatorCommands, mrac (its group only)

/// msg::Diagnosis of the diagnoser instance `name` (scenario `diagnosers[].name`).
inline std::string diagnosis(const std::string& name) { return "diagnosis/" + name; }
/// msg::Excitation of the diagnoser instance `name`, consumed by the plant.
inline std::string excitation(const std::string& name) { return "excitation/" + name; }

}  // namespace fdisim::topics
