// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

#include "config/scenario.h"
#include "config/yaml_reader.h"
#include "model/aircraft_params.h"

// `aircraft:` as a scenario or a diagnoser names it, and the scenario's surface clones that
// both the truth and a diagnoser's own aircraft get.
namespace fdisim::config::detail {

/// An aircraft map (inlined) or the path of an aircraft file, relative to the folder of the
/// file that names it. `path` gets the resolved path (the naming file itself when inlined).
model::AircraftParams read_aircraft_entry(const Value& v, std::string& path);

/// `aircraft` with each clone appended in order (checked against the truth when it was read).
model::AircraftParams with_surface_clones(model::AircraftParams aircraft,
                                          const std::vector<SurfaceCloneSpec>& clones);

/// Refuses (at `where`) a diagnoser's own aircraft whose surfaces are not the truth's: the
/// same names, groups and order, since commands, faults and verdicts index surfaces.
void check_same_surfaces(const Value& where, const model::AircraftParams& own,
                         const model::AircraftParams& truth);

}  // namespace fdisim::config::detail
