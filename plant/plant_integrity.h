// SPDX-License-Identifier: MIT
#pragma once

#include <string>

#include "plant/aircraft_plant.h"

// The plant's output checked each step (issue 24: "a run that says ok is ok"): a state that is
// not finite, or that no small aircraft can reach, means the integration or a model failed, and
// the run must end there naming the field, not go on and report metrics of NaN.
namespace fdisim::plant {

/// Bounds no small aircraft reaches in flight; beyond them the numbers are an integration or a
/// model failure, not a flight (a crash is a flight: altitude is not bounded).
struct PlausibleBounds {
  double max_speed_mps = 340.0;        ///< the speed of sound at sea level
  double max_rate_radps = 50.0;        ///< about 8 revolutions per second about any axis
  double max_quaternion_error = 1e-3;  ///< | |q_NB| - 1 |
};

/// The first field of `out` that is not finite or not plausible, as "field = value (why)";
/// empty when every field is.
std::string first_implausible_field(const AircraftPlant::Output& out,
                                    const PlausibleBounds& bounds = {});

}  // namespace fdisim::plant
