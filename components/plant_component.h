// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

#include "config/scenario.h"
#include "fdisim_diagnosis.h"
#include "fdisim_msgs.h"
#include "plant/aircraft_plant.h"
#include "plant/fault_events.h"
#include "runtime/component.h"
#include "runtime/membership.h"

namespace fdisim::components {

/// The aircraft: actuators, faults, rigid body.
/// Consumes actuator_commands (previous step: the loop's delayed edge; optional, the trim
/// commands are held without an autopilot) and excitation/<name> of each exciting diagnoser
/// (previous step), added to the named surface's command. Produces aircraft_state,
/// surface_deflections, fault_truth at every step it runs; fault_events at every step when the
/// scenario has faults (surface or sensor: the whole schedule), wind when it has wind (neither
/// is declared otherwise, so that a plain run's fingerprint is unchanged).
/// With `mrac_surfaces` (the scenario has an mrac component) it also consumes mrac_commands
/// (previous step) and takes those surfaces' commands from it instead of actuator_commands.
/// The scenario's test inputs are added to their surfaces' commands at every step k > 0
/// (value at t = k dt).
class PlantComponent final : public runtime::Component {
 public:
  /// What decides the plant's ports besides the fixed ones; the assembly derives it from the
  /// scenario without building a plant.
  struct PortOptions {
    bool fault_events = false;  ///< publish fault_events (the scenario has faults)
    bool wind = false;          ///< publish wind
    bool mrac = false;          ///< consume mrac_commands
    std::vector<std::string> excitation_sources;  ///< the exciting diagnosers
  };
  static runtime::ComponentDecl declaration(const PortOptions& options, int rate_divider);

  /// Throws std::invalid_argument when `ports` disagrees with what the blocks say (faults
  /// without fault_events, wind without a wind model, mrac without mrac surfaces, ...).
  PlantComponent(plant::AircraftPlant::Params params, int rate_divider, PortOptions ports,
                 plant::FaultEventSchedule::Params fault_schedule = {},
                 std::vector<int> mrac_surfaces = {},
                 std::vector<config::TestInputSpec> test_inputs = {}, std::int64_t dt_ns = 0);

  /// With a membership, an excitation sample of step s is applied only when its diagnoser is
  /// the active one at s: a shadow diagnoser's test signal never reaches the aircraft.
  void set_membership(const runtime::Membership* membership) { membership_ = membership; }

  void connect(runtime::Ports& ports) override;
  void step(std::int64_t k) override;

 private:
  const runtime::Membership* membership_ = nullptr;
  runtime::Input<msg::ActuatorCommands> commands_in_;
  runtime::Input<msg::ActuatorCommands> mrac_in_;
  std::vector<runtime::Input<msg::Excitation>> excitations_in_;
  runtime::Output<msg::AircraftState> state_out_;
  runtime::Output<msg::SurfaceDeflections> surfaces_out_;
  runtime::Output<msg::FaultTruth> faults_out_;
  runtime::Output<msg::FaultEvents> events_out_;
  runtime::Output<msg::Wind> wind_out_;

  plant::AircraftPlant plant_;
  plant::FaultEventSchedule schedule_;
  std::vector<std::string> excitation_sources_;
  std::vector<int> mrac_surfaces_;  // surfaces whose command comes from mrac_commands
  std::vector<config::TestInputSpec> test_inputs_;
  std::int64_t dt_ns_;
  msg::FaultEvents events_msg_;
  msg::Wind wind_msg_;
  plant::AircraftPlant::Input held_;     // the command in force (zero-order hold)
  plant::AircraftPlant::Input applied_;  // held_ plus the excitations in force
  msg::AircraftState state_msg_;
  msg::SurfaceDeflections surfaces_msg_;
  msg::FaultTruth faults_msg_;
};

}  // namespace fdisim::components
