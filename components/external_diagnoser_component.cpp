// SPDX-License-Identifier: MIT
#include "components/external_diagnoser_component.h"

#include <algorithm>
#include <stdexcept>

#include "components/topics.h"

namespace fdisim::components {

ExternalDiagnoserComponent::ExternalDiagnoserComponent(std::string name, int rate_divider,
                                                       std::vector<std::string> inputs)
    : Component(std::move(name), rate_divider), inputs_(std::move(inputs)) {}

void ExternalDiagnoserComponent::connect(runtime::Ports& ports) {
  using runtime::Edge;
  auto reads = [&](const char* topic) {
    return std::find(inputs_.begin(), inputs_.end(), topic) != inputs_.end();
  };
  // The edges of the built-in DiagnoserComponent, so that an external scheme sees the same data.
  if (reads(topics::kSensorReadings)) {
    readings_in_ = ports.input<msg::SensorReadings>(topics::kSensorReadings, Edge::same_step);
  }
  if (reads(topics::kRedundantSensorReadings)) {
    redundant_in_ = ports.input<msg::RedundantSensorReadings>(topics::kRedundantSensorReadings,
                                                              Edge::same_step);
  }
  if (reads(topics::kActuatorCommands)) {
    commands_in_ =
        ports.input<msg::ActuatorCommands>(topics::kActuatorCommands, Edge::previous_step);
  }
  if (reads(topics::kSurfaceDeflections)) {
    surfaces_in_ =
        ports.input<msg::SurfaceDeflections>(topics::kSurfaceDeflections, Edge::same_step);
  }
  diagnosis_out_ = ports.output<msg::Diagnosis>(topics::diagnosis(name()));
}

void ExternalDiagnoserComponent::step(std::int64_t k) {
  throw std::logic_error("diagnoser '" + name() + "' is external: step " + std::to_string(k) +
                         " is computed by its own process");
}

}  // namespace fdisim::components
