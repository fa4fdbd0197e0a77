// SPDX-License-Identifier: MIT
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "diagnosis/diagnoser.h"
#include "fdisim_diagnosis.h"
#include "fdisim_msgs.h"
#include "runtime/component.h"

namespace fdisim::components {

/// Any FDI scheme (diagnosis::Diagnoser) as a component named after its scenario instance.
/// Consumes sensor_readings (same step), redundant_sensor_readings (same step, optional),
/// actuator_commands (previous step, optional), surface_deflections (same step, optional). Produces
/// diagnosis/<name> at every step it runs and, when the scheme excites, excitation/<name> (consumed
/// by the plant, previous step).
class DiagnoserComponent final : public runtime::Component {
 public:
  DiagnoserComponent(std::string name, int rate_divider, std::int64_t base_dt_ns,
                     std::unique_ptr<diagnosis::Diagnoser> diagnoser, bool excites);

  /// Its ports (the constructor declares the same): they depend on its kind only through
  /// whether it excites, never on the scheme, so no scheme is built to learn them.
  static runtime::ComponentDecl declaration(const std::string& name, int rate_divider,
                                            bool excites);
  /// The ports of a diagnoser of kind external (a process of the user's, docs/PROTOCOL.md),
  /// which fdisim never builds: the topics of `inputs` with the edges a built-in diagnoser
  /// reads them over (all required), and diagnosis/<name>.
  static runtime::ComponentDecl external_declaration(const std::string& name, int rate_divider,
                                                     const std::vector<std::string>& inputs);

  /// Builds the scheme afresh (from the scenario), for a diagnoser that is removed and added
  /// again: it rejoins from its initial state.
  using Factory = std::function<std::unique_ptr<diagnosis::Diagnoser>()>;
  void set_factory(Factory factory) { factory_ = std::move(factory); }

  void connect(runtime::Ports& ports) override;
  void step(std::int64_t k) override;
  void rejoin(std::int64_t k) override;

  const diagnosis::Diagnoser& diagnoser() const { return *diagnoser_; }
  /// Wall time spent in the scheme's step() [ns] and the number of its steps (cost per step
  /// for campaign reports). Timing only: never part of the record or the fingerprint.
  std::int64_t step_wall_ns() const { return step_wall_ns_; }
  std::int64_t steps_run() const { return steps_run_; }

 private:
  runtime::Input<msg::SensorReadings> readings_in_;
  runtime::Input<msg::RedundantSensorReadings> redundant_in_;
  runtime::Input<msg::ActuatorCommands> commands_in_;
  runtime::Input<msg::SurfaceDeflections> surfaces_in_;
  runtime::Output<msg::Diagnosis> diagnosis_out_;
  runtime::Output<msg::Excitation> excitation_out_;

  std::unique_ptr<diagnosis::Diagnoser> diagnoser_;
  Factory factory_;
  bool excites_;
  std::int64_t dt_ns_ = 0;
  diagnosis::Observation observation_;
  diagnosis::Verdict verdict_;
  msg::Diagnosis diagnosis_msg_;
  msg::Excitation excitation_msg_;
  std::int64_t step_wall_ns_ = 0;
  std::int64_t steps_run_ = 0;
};

}  // namespace fdisim::components
