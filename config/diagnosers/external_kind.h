// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

#include "config/diagnoser_kinds.h"

namespace fdisim::config {

/// The topics an external diagnoser may read (its `inputs:`), each with the edge a built-in
/// diagnoser uses: sensor_readings, redundant_sensor_readings and surface_deflections same
/// step, actuator_commands previous step.
inline const std::vector<std::string> kExternalInputs = {
    "sensor_readings", "redundant_sensor_readings", "actuator_commands", "surface_deflections"};

/// Stands in for the user's process wherever fdisim needs to know the diagnoser: the recorder
/// (CSV columns, scoring) and the dataflow (its ports). Never stepped: the user's process is.
class ExternalDiagnoser final : public diagnosis::Diagnoser {
 public:
  ExternalDiagnoser(std::string name, std::vector<std::string> targets,
                    std::vector<std::string> signals, std::vector<std::string> inputs);

  const std::vector<std::string>& target_names() const override { return targets_; }
  const std::vector<std::string>& signal_names() const override { return signals_; }
  /// Topics it reads, in kExternalInputs order.
  const std::vector<std::string>& inputs() const { return inputs_; }
  /// Throws std::logic_error: fdisim has no code for this diagnoser.
  void step(const diagnosis::Observation& in, diagnosis::Verdict& out) override;

 private:
  std::string name_;
  std::vector<std::string> targets_;
  std::vector<std::string> signals_;
  std::vector<std::string> inputs_;
};

/// Kind `external`: a diagnoser that runs as its own process, written by the user against
/// the IDL (docs/PROTOCOL.md). fdisim does not start it: `fdisim launch` waits for it to
/// join, the recorder records and scores its `diagnosis/<name>` like any other; `fdisim run`
/// refuses the scenario. Params: `targets` (names it may isolate, the indices of its
/// isolated_target), `signals` (names of its signal columns, at most 48) and `inputs`
/// (topics it reads, default [sensor_readings]).
DiagnoserKind external_kind();

inline constexpr const char* kExternalKind = "external";

/// The stand-in of the external diagnoser `spec` (its targets, signals and inputs, read from
/// its params; there is no scheme to build). Throws std::invalid_argument for another kind.
ExternalDiagnoser external_diagnoser(const Scenario& scenario, const DiagnoserSpec& spec);

/// The scenario's diagnosers of kind `external`, in scenario order.
std::vector<const DiagnoserSpec*> external_diagnosers(const Scenario& scenario);

/// Throws ConfigError at the first external diagnoser's `kind:` line: the scenario needs
/// processes fdisim does not start, so `what` (e.g. "fdisim run") cannot run it.
void refuse_external_diagnosers(const Scenario& scenario, const std::string& what);

}  // namespace fdisim::config
