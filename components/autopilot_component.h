// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "components/sample_checks.h"
#include "control/autopilot.h"
#include "fdisim_diagnosis.h"
#include "fdisim_msgs.h"
#include "runtime/component.h"
#include "runtime/membership.h"

namespace fdisim::components {

/// The autopilot. Consumes sensor_readings (same step). Produces actuator_commands.
/// With a reconfiguration (scenario `components.autopilot.reconfigure: true`) it also consumes
/// diagnosis/<name> of every diagnoser (previous step, optional) and, when the sample's
/// diagnoser is the active one at the sample's step and it isolates a surface, allocates that
/// surface's group around it (control::Autopilot::step's `available`).
class AutopilotComponent final : public runtime::Component {
 public:
  /// What the reconfiguration needs to know of the diagnosers.
  struct Reconfiguration {
    struct Source {
      std::string name;                 ///< diagnoser instance
      std::vector<int> target_surface;  ///< its target index -> surface index, -1: not a surface
    };
    std::vector<Source> sources;
    const runtime::Membership* membership = nullptr;  ///< nullptr: every source counts
  };

  /// Without a reconfiguration it ignores the diagnosers.
  AutopilotComponent(control::Autopilot::Params params, int rate_divider = 1,
                     std::optional<Reconfiguration> reconfiguration = std::nullopt);

  /// Its ports: `reconfigure_from` lists the diagnosers whose verdicts it reads (empty without
  /// a reconfiguration). The constructor declares the same from its Reconfiguration.
  static runtime::ComponentDecl declaration(int rate_divider,
                                            const std::vector<std::string>& reconfigure_from);

  void connect(runtime::Ports& ports) override;
  void step(std::int64_t k) override;

  /// The surfaces the allocator used at the last step (bit i: surface i).
  control::Autopilot::SurfaceMask available() const { return available_; }

 private:
  control::Autopilot::SurfaceMask availability(std::int64_t k) const;

  runtime::Input<msg::SensorReadings> readings_in_;
  std::vector<runtime::Input<msg::Diagnosis>> diagnoses_in_;
  runtime::Output<msg::ActuatorCommands> commands_out_;

  control::Autopilot autopilot_;
  bool reconfigure_ = false;
  Reconfiguration reconfiguration_;
  control::Autopilot::SurfaceMask available_ = control::Autopilot::kAllSurfaces;
  msg::ActuatorCommands commands_msg_;
  CommandLimits limits_;  ///< each surface's travel, for the check of every command
};

}  // namespace fdisim::components
