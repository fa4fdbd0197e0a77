// SPDX-License-Identifier: MIT
#include "components/mrac_component.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "components/topics.h"

namespace fdisim::components {

namespace {
constexpr std::size_t kMaxSignals = 48;  // msg::Diagnosis::signals
}

MracComponent::MracComponent(Params params, int rate_divider)
    : Component(declaration(rate_divider)), p_(std::move(params)), mrac_(p_.mrac) {
  if (p_.group_surfaces.empty()) {
    throw std::invalid_argument("mrac: group_surfaces: expected at least one surface");
  }
  for (int s : p_.group_surfaces) {
    if (s < 0 || s >= static_cast<int>(p_.trim_deflection_rad.size()) || s >= 12) {
      throw std::invalid_argument("mrac: group_surfaces: index out of range");
    }
  }
  if (p_.reference != "hold" && p_.reference != "step" && p_.reference != "sine") {
    throw std::invalid_argument("mrac: reference: expected hold, step or sine");
  }
  if (signal_names().size() > kMaxSignals) {
    throw std::invalid_argument("mrac: more than 48 signals");
  }
  signal_names_ = signal_names();
  limits_.min_rad.assign(p_.trim_deflection_rad.size(), p_.min_rad);
  limits_.max_rad.assign(p_.trim_deflection_rad.size(), p_.max_rad);
}

std::vector<std::string> MracComponent::signal_names() const {
  std::vector<std::string> names{"r", "y"};
  for (const std::string& n : mrac_.signal_names()) names.push_back(n);
  return names;
}

double MracComponent::reference_at(std::int64_t k) const {
  const double t_s = static_cast<double>(k * p_.dt_ns) * 1e-9;
  if (p_.reference == "step") return t_s >= p_.start_s ? p_.amplitude_rad : 0.0;
  if (p_.reference == "sine")
    return p_.amplitude_rad * std::sin(p_.omega_radps * t_s);  // Rupp Fig. 17
  return 0.0;
}

runtime::ComponentDecl MracComponent::declaration(int rate_divider) {
  runtime::ComponentDecl d{"mrac", rate_divider};
  d.input<msg::SensorReadings>(topics::kSensorReadings, runtime::Edge::same_step);
  d.output<msg::ActuatorCommands>(topics::kMracCommands);
  d.output<msg::Diagnosis>(topics::diagnosis(d.name));
  return d;
}

void MracComponent::connect(runtime::Ports& ports) {
  readings_in_ = ports.input<msg::SensorReadings>(topics::kSensorReadings);
  commands_out_ = ports.output<msg::ActuatorCommands>(topics::kMracCommands);
  signals_out_ = ports.output<msg::Diagnosis>(topics::diagnosis(name()));
}

void MracComponent::step(std::int64_t k) {
  const msg::SensorReadings* readings = readings_in_.at(k);
  if (!readings) throw std::logic_error("mrac: no sensor_readings for step " + std::to_string(k));
  const double r = reference_at(k);
  const double y = readings->euler_rad()[1] - p_.trim_pitch_rad;
  const control::mrac::Mrac::Output out = mrac_.step({r, y});

  const auto n = static_cast<std::uint16_t>(p_.trim_deflection_rad.size());
  commands_msg_.count(n);
  commands_msg_.command_rad().fill(0.0);
  for (int s : p_.group_surfaces) {
    // trim + v0 (the deviation the design linearised for), within the surface's limits.
    commands_msg_.command_rad()[static_cast<std::size_t>(s)] = std::clamp(
        p_.trim_deflection_rad[static_cast<std::size_t>(s)] + out.v0, p_.min_rad, p_.max_rad);
  }
  commands_msg_.throttle_cmd(0.0);
  require_sound(name(), k, topics::kMracCommands,
                first_invalid_field(commands_msg_, limits_, p_.group_surfaces));
  commands_out_.publish(k, commands_msg_);

  std::vector<double> values{r, y};
  for (double v : mrac_.signal_values(out)) values.push_back(v);
  signals_msg_.fault_detected(false);
  signals_msg_.isolated_target(-1);
  signals_msg_.under_test(-1);
  signals_msg_.signal_count(static_cast<std::uint16_t>(values.size()));
  for (std::size_t i = 0; i < kMaxSignals; ++i) {
    signals_msg_.signals()[i] = i < values.size() ? values[i] : 0.0;
  }
  require_sound(name(), k, topics::diagnosis(name()),
                first_invalid_field(signals_msg_, 0, signal_names_));
  signals_out_.publish(k, signals_msg_);
}

}  // namespace fdisim::components
