// SPDX-License-Identifier: MIT
#pragma once

#include "config/scenario.h"
#include "control/autopilot.h"
#include "model/trim.h"
#include "plant/aircraft_plant.h"
#include "plant/fault_events.h"
#include "plant/sensor_suite.h"

// From a scenario to each block's Params. Every process of a run derives its block from the
// same scenario file with these functions, so one process and many build identical blocks.
namespace fdisim::setup {

/// The initial straight-and-level trim of the scenario (deterministic).
model::TrimPoint trim_for(const config::Scenario& scenario);

plant::AircraftPlant::Params plant_params(const config::Scenario& scenario,
                                          const model::TrimPoint& trim);
plant::SensorSuite::Params sensor_params(const config::Scenario& scenario);
/// The wind block of the scenario's wind: section (call only when s.wind.enabled); its
/// stream is derive_seed(seed, "wind").
model::WindParams wind_params(const config::Scenario& scenario);
/// The schedule of every fault (surface and sensor) in the scenario's list order.
plant::FaultEventSchedule::Params fault_schedule_params(const config::Scenario& scenario);
control::Autopilot::Params autopilot_params(const config::Scenario& scenario,
                                            const model::TrimPoint& trim);

/// The run id every sample carries: a hash of the resolved scenario text, so that it is the
/// same in every process of a run and in every repetition of it.
std::uint64_t run_id_for(const config::Scenario& scenario);

}  // namespace fdisim::setup
