// SPDX-License-Identifier: MIT
#include "components/plant_component.h"

#include <bitset>
#include <stdexcept>
#include <string>

#include "components/msg_convert.h"
#include "components/sample_checks.h"
#include "components/topics.h"
#include "plant/plant_integrity.h"

namespace fdisim::components {

runtime::ComponentDecl PlantComponent::declaration(const PortOptions& o, int rate_divider) {
  using runtime::Edge;
  runtime::ComponentDecl d{"plant", rate_divider};
  // Optional: without an autopilot the trim commands are held.
  d.input<msg::ActuatorCommands>(topics::kActuatorCommands, Edge::previous_step,
                                 runtime::Need::optional);
  if (o.mrac) d.input<msg::ActuatorCommands>(topics::kMracCommands, Edge::previous_step);
  d.output<msg::AircraftState>(topics::kAircraftState);
  d.output<msg::SurfaceDeflections>(topics::kSurfaceDeflections);
  d.output<msg::FaultTruth>(topics::kFaultTruth);
  for (const std::string& source : o.excitation_sources) {
    d.input<msg::Excitation>(topics::excitation(source), Edge::previous_step,
                             runtime::Need::required, runtime::Use::while_active);
  }
  if (o.fault_events) d.output<msg::FaultEvents>(topics::kFaultEvents);
  if (o.wind) d.output<msg::Wind>(topics::kWind);
  return d;
}

PlantComponent::PlantComponent(plant::AircraftPlant::Params params, int rate_divider,
                               PortOptions ports, plant::FaultEventSchedule::Params fault_schedule,
                               std::vector<int> mrac_surfaces,
                               std::vector<config::TestInputSpec> test_inputs, std::int64_t dt_ns)
    : Component(declaration(ports, rate_divider)),
      plant_(std::move(params)),
      schedule_(std::move(fault_schedule)),
      excitation_sources_(std::move(ports.excitation_sources)),
      mrac_surfaces_(std::move(mrac_surfaces)),
      test_inputs_(std::move(test_inputs)),
      dt_ns_(dt_ns) {
  if (ports.fault_events == schedule_.params().windows.empty() ||
      ports.wind != plant_.params().wind.has_value() || ports.mrac == mrac_surfaces_.empty()) {
    throw std::invalid_argument("plant: its ports disagree with its blocks (fault_events: " +
                                std::to_string(ports.fault_events) +
                                ", wind: " + std::to_string(ports.wind) +
                                ", mrac: " + std::to_string(ports.mrac) + ")");
  }
  held_.command_rad = plant_.params().initial_deflection_rad;
  held_.throttle_cmd = plant_.params().initial_throttle;
}

void PlantComponent::connect(runtime::Ports& ports) {
  commands_in_ = ports.input<msg::ActuatorCommands>(topics::kActuatorCommands);
  mrac_in_ = ports.input_if_declared<msg::ActuatorCommands>(topics::kMracCommands);
  state_out_ = ports.output<msg::AircraftState>(topics::kAircraftState);
  surfaces_out_ = ports.output<msg::SurfaceDeflections>(topics::kSurfaceDeflections);
  faults_out_ = ports.output<msg::FaultTruth>(topics::kFaultTruth);
  excitations_in_.clear();
  for (const std::string& source : excitation_sources_) {
    excitations_in_.push_back(ports.input<msg::Excitation>(topics::excitation(source)));
  }
  events_out_ = ports.output_if_declared<msg::FaultEvents>(topics::kFaultEvents);
  wind_out_ = ports.output_if_declared<msg::Wind>(topics::kWind);
}

void PlantComponent::step(std::int64_t k) {
  if (k > 0) {
    if (const msg::ActuatorCommands* command = commands_in_.at(k)) {
      held_ = convert::plant_input_from_msg(*command);
    } else if (commands_in_.connected()) {
      throw std::logic_error("plant: no actuator_commands for step " + std::to_string(k));
    }
  }
  if (k > 0 && !mrac_surfaces_.empty()) {
    const msg::ActuatorCommands* mrac = mrac_in_.at(k);
    if (!mrac) throw std::logic_error("plant: no mrac_commands for step " + std::to_string(k));
    for (int s : mrac_surfaces_)
      held_.command_rad[s] = mrac->command_rad()[static_cast<std::size_t>(s)];
  }
  applied_ = held_;
  if (k > 0) {
    for (std::size_t i = 0; i < excitations_in_.size(); ++i) {
      const msg::Excitation* e = excitations_in_[i].at(k);
      if (e && membership_ &&
          membership_->active_at(static_cast<std::int64_t>(e->header().step())) !=
              excitation_sources_[i]) {
        continue;  // a shadow diagnoser's excitation
      }
      if (!e) continue;
      // The plant is the one consumer that knows the surfaces: it checks the sample on intake.
      require_sound(name(), k, topics::excitation(excitation_sources_[i]),
                    first_invalid_field(*e, static_cast<int>(applied_.command_rad.size())));
      if (e->surface() >= 0) applied_.command_rad[e->surface()] += e->value_rad();
    }
    for (const config::TestInputSpec& input : test_inputs_) {
      if (input.surface_index >= 0 && input.surface_index < applied_.command_rad.size()) {
        applied_.command_rad[input.surface_index] += config::test_input_rad(input, k * dt_ns_);
      }
    }
  }
  const plant::AircraftPlant::Output& out =
      k == 0 ? plant_.initial_output() : plant_.step(k, applied_);
  // Ends the run here rather than publish a state no flight has (issue 24): exit 1 naming it.
  if (const std::string why = plant::first_implausible_field(out); !why.empty()) {
    throw std::runtime_error("plant: step " + std::to_string(k) + ": " + why);
  }
  convert::to_msg(out, state_msg_);
  convert::to_msg(out, surfaces_msg_);
  convert::to_msg(out, static_cast<int>(std::bitset<32>(out.stuck_mask).count()), faults_msg_);
  state_out_.publish(k, state_msg_);
  surfaces_out_.publish(k, surfaces_msg_);
  faults_out_.publish(k, faults_msg_);
  if (events_out_.connected()) {
    convert::to_msg(schedule_.step(k), events_msg_);
    events_out_.publish(k, events_msg_);
  }
  if (wind_out_.connected()) {
    convert::to_msg(out.wind, wind_msg_);
    wind_out_.publish(k, wind_msg_);
  }
}

}  // namespace fdisim::components
