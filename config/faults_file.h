// SPDX-License-Identifier: MIT
#pragma once

// The scenario's `faults:` (docs/SCENARIO.md, Faults): read and written through its table
// (fault_fields.h), then checked against the rest of the scenario.

#include <vector>

#include <yaml-cpp/yaml.h>

#include "config/field_visitors.h"
#include "config/scenario.h"
#include "config/yaml_reader.h"

namespace fdisim::config::detail {

/// Reads `faults:` into s.faults; the aircraft, sensors and duration are read already.
void read_faults(const std::vector<Value>& items, Scenario& s);
/// `faults:` of the resolved scenario, a one-line map per fault.
void write_faults(YAML::Emitter& out, const Scenario& s);

/// Every key of surface faults (sensor: false) or of sensor faults: the common keys, then each
/// kind's, its doc led by the kinds that take it.
std::vector<FieldDoc> describe_faults(bool sensor);

}  // namespace fdisim::config::detail
