// SPDX-License-Identifier: MIT
#include "diagnosis/mmae/mmae_diagnoser.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fdisim::diagnosis {

namespace {

double channel_value(const Observation& in, int channel) {
  if (channel >= MmaeObservationMap::kBodyVelocity) {
    // Calm air: the air-relative velocity is the body velocity. Inverse of the plant's air
    // data (alpha = atan2(w, u), beta = asin(v / V)).
    const double V = in.airspeed_mps, ca = std::cos(in.alpha_rad), sa = std::sin(in.alpha_rad);
    const double cb = std::cos(in.beta_rad), sb = std::sin(in.beta_rad);
    const int axis = channel - MmaeObservationMap::kBodyVelocity;
    return axis == 0 ? V * ca * cb : axis == 1 ? V * sb : V * sa * cb;
  }
  if (channel >= MmaeObservationMap::kRedundant) {
    const int i = channel - MmaeObservationMap::kRedundant;
    return i < in.redundant_count ? in.redundant[static_cast<std::size_t>(i)] : 0.0;
  }
  switch (channel) {
    case 0:
      return in.airspeed_mps;
    case 1:
      return in.alpha_rad;
    case 2:
      return in.beta_rad;
    case 3:
    case 4:
    case 5:
      return in.gyro_B_radps(channel - 3);
    case 6:
    case 7:
    case 8:
      return in.accel_B_mps2(channel - 6);
    case 9:
    case 10:
    case 11:
      return in.euler_rad(channel - 9);
    default:
      return in.altitude_m;
  }
}

int position_of(const std::vector<int>& list, int value) {
  const auto it = std::find(list.begin(), list.end(), value);
  return it == list.end() ? -1 : static_cast<int>(it - list.begin());
}

void check_signals(const std::vector<std::string>& signals) {
  if (signals.size() > 48) {
    throw std::invalid_argument("mmae: " + std::to_string(signals.size()) +
                                " signals, expected at most 48 (monitor fewer components)");
  }
}

}  // namespace

bool mmae_input_output(const Observation& in, const MmaeObservationMap& map, Eigen::VectorXd& u,
                       Eigen::VectorXd& y) {
  const std::size_t inputs = map.input_surface.size();
  if (!in.has_commands && map.held_input.size() != inputs) return false;
  u.resize(static_cast<Eigen::Index>(inputs));
  for (std::size_t i = 0; i < inputs; ++i) {
    const int s = map.input_surface[i];
    u(static_cast<Eigen::Index>(i)) = !in.has_commands ? map.held_input[i]
                                      : s < 0          ? map.throttle_gain * in.throttle_cmd
                                                       : in.command_rad[s];
  }
  for (const MmaeObservationMap::TestInput& t : map.test_inputs) {
    if (in.t_s < t.start_s) continue;
    const int i = position_of(map.input_surface, t.surface);
    if (i >= 0) u(i) += t.amplitude_rad * std::sin(t.omega_radps * (in.t_s - t.start_s));
  }
  y.resize(static_cast<Eigen::Index>(map.output_channel.size()));
  for (std::size_t i = 0; i < map.output_channel.size(); ++i) {
    y(static_cast<Eigen::Index>(i)) = channel_value(in, map.output_channel[i]);
  }
  return true;
}

std::vector<int> hypothesis_targets(const std::vector<Hypothesis>& hypotheses,
                                    const std::vector<int>& actuator_target,
                                    const std::vector<int>& sensor_target) {
  std::vector<int> targets;
  for (const Hypothesis& h : hypotheses) {
    int t = -1;
    if (h.order() == 1 && h.failed_actuators.size() == 1) {
      t = actuator_target.at(static_cast<std::size_t>(h.failed_actuators[0]));
    } else if (h.order() == 1) {
      t = sensor_target.at(static_cast<std::size_t>(h.failed_sensors[0]));
    }
    targets.push_back(t);
  }
  return targets;
}

std::vector<std::string> csv_signal_names(const std::vector<std::string>& names) {
  std::vector<std::string> out = names;
  for (std::string& n : out) std::replace(n.begin(), n.end(), ':', '_');
  return out;
}

DiagnoserNames MmaeDiagnoser::names(const Mmae::Params& params,
                                    std::vector<std::string> target_names) {
  return {std::move(target_names), csv_signal_names(Mmae::signal_names(params))};
}

DiagnoserNames EmmaeDiagnoser::names(const Emmae::Params& params,
                                     std::vector<std::string> target_names) {
  return {std::move(target_names), csv_signal_names(Emmae::signal_names(params))};
}

MmaeDiagnoser::MmaeDiagnoser(Mmae::Params params, MmaeObservationMap map,
                             std::vector<std::string> target_names)
    : bank_(std::move(params)), map_(std::move(map)), targets_(std::move(target_names)) {
  signals_ = csv_signal_names(bank_.signal_names());
  check_signals(signals_);
  // Model input / output index -> target index (monitored actuators first, then sensors).
  const Mmae::Params& p = bank_.params();
  std::vector<int> actuator_target(static_cast<std::size_t>(p.model.inputs()), -1);
  std::vector<int> sensor_target(static_cast<std::size_t>(p.model.outputs()), -1);
  for (std::size_t i = 0; i < p.monitored_actuators.size(); ++i) {
    actuator_target.at(static_cast<std::size_t>(p.monitored_actuators[i])) = static_cast<int>(i);
  }
  for (std::size_t i = 0; i < p.monitored_sensors.size(); ++i) {
    sensor_target.at(static_cast<std::size_t>(p.monitored_sensors[i])) =
        static_cast<int>(p.monitored_actuators.size() + i);
  }
  hypothesis_target_ = hypothesis_targets(bank_.hypotheses(), actuator_target, sensor_target);
}

void MmaeDiagnoser::step(const Observation& in, Verdict& out) {
  out.excite_surface = -1;
  if (!mmae_input_output(in, map_, input_.u, input_.y)) return;
  const Mmae::Output r = bank_.step(input_);
  if (!r.valid) return;
  out.fault_detected = r.fault_detected;
  out.isolated = r.declared >= 0 ? hypothesis_target_[static_cast<std::size_t>(r.declared)] : -1;
  const Eigen::VectorXd s = bank_.signals(r);
  for (Eigen::Index i = 0; i < s.size(); ++i) out.signals[static_cast<std::size_t>(i)] = s(i);
}

EmmaeDiagnoser::EmmaeDiagnoser(Emmae::Params params, MmaeObservationMap map,
                               std::vector<std::string> target_names)
    : bank_(std::move(params)), map_(std::move(map)), targets_(std::move(target_names)) {
  signals_ = csv_signal_names(bank_.signal_names());
  check_signals(signals_);
  // Emmae's hypotheses: no failure, the actuators, the sensors, as listed = the targets.
  hypothesis_target_.push_back(-1);
  for (std::size_t i = 0; i + 1 < bank_.hypothesis_names().size(); ++i) {
    hypothesis_target_.push_back(static_cast<int>(i));
  }
}

void EmmaeDiagnoser::step(const Observation& in, Verdict& out) {
  out.excite_surface = -1;
  if (!mmae_input_output(in, map_, input_.u, input_.y)) return;
  const Emmae::Output r = bank_.step(input_);
  if (!r.valid) return;
  out.fault_detected = r.fault_detected;
  out.isolated = r.declared >= 0 ? hypothesis_target_[static_cast<std::size_t>(r.declared)] : -1;
  const Eigen::VectorXd s = bank_.signals(r);
  for (Eigen::Index i = 0; i < s.size(); ++i) out.signals[static_cast<std::size_t>(i)] = s(i);
}

}  // namespace fdisim::diagnosis
