// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

#include "runtime/component.h"
#include "fdisim_diagnosis.h"
#include "fdisim_msgs.h"

namespace fdisim::components {

/// The place of an external diagnoser (kind `external`) in the dataflow: it declares the ports
/// the user's process has (its `inputs:` and diagnosis.<name>) so that every writer knows how
/// many readers to expect and the recorder reads its verdicts. fdisim never steps it.
class ExternalDiagnoserComponent final : public runtime::Component {
 public:
  ExternalDiagnoserComponent(std::string name, int rate_divider, std::vector<std::string> inputs);

  void connect(runtime::Ports& ports) override;
  /// Throws std::logic_error: the user's process computes this member's steps.
  void step(std::int64_t k) override;

 private:
  std::vector<std::string> inputs_;
  runtime::Input<msg::SensorReadings> readings_in_;
  runtime::Input<msg::RedundantSensorReadings> redundant_in_;
  runtime::Input<msg::ActuatorCommands> commands_in_;
  runtime::Input<msg::SurfaceDeflections> surfaces_in_;
  runtime::Output<msg::Diagnosis> diagnosis_out_;
};

}  // namespace fdisim::components
