// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "fdisim_diagnosis.h"
#include "fdisim_msgs.h"

// Each component's output checked before it is published, and each diagnosis sample checked
// when the recorder takes it (an external member's too): issue 24, "a run that says ok is ok".
// A sample that fails ends the run with exit 1 naming the component, the step and the field,
// rather than feeding NaN or a target that does not exist into the scores. Each function returns
// "" when the sample is sound, else "field = value (why)".
namespace fdisim::components {

/// Every reading finite (a sensor fault changes a reading, never to NaN or infinity).
std::string first_invalid_field(const msg::SensorReadings& r);
std::string first_invalid_field(const msg::RedundantSensorReadings& r);

/// A surface's travel, in aircraft order.
struct CommandLimits {
  std::vector<double> min_rad;
  std::vector<double> max_rad;
};

/// One command per surface, each finite and within the surface's travel (the producers clamp
/// to it), throttle within [0, 1]; `used` lists the surfaces the producer commands (all when
/// empty).
/// `count`, or std::invalid_argument naming `what` when it exceeds the `capacity` of the
/// sample's fixed-size IDL array: a consumer never reads past it (only a forged or corrupt
/// sample has such a count; every member checks its own outputs before publishing them).
int checked_count(unsigned count, std::size_t capacity, const char* what);

std::string first_invalid_field(const msg::ActuatorCommands& c, const CommandLimits& limits,
                                const std::vector<int>& used = {});

/// The isolated and tested targets -1 or one of the diagnoser's `targets`, one signal per name
/// of `signals`, none infinite. A NaN signal means "no value at this step" (e.g. EMMAE's failure
/// parameter of the no-fault hypothesis) and is allowed; the verdict itself is integers.
std::string first_invalid_field(const msg::Diagnosis& d, int targets,
                                const std::vector<std::string>& signals);

/// The excited surface -1 or a surface of the aircraft, its value finite.
std::string first_invalid_field(const msg::Excitation& e, int surfaces);

/// Throws std::runtime_error "<component>: step <k>: <topic>: <problem>" when `problem` is not
/// empty: the run ends there with exit 1.
void require_sound(const std::string& component, std::int64_t k, const std::string& topic,
                   const std::string& problem);

}  // namespace fdisim::components
