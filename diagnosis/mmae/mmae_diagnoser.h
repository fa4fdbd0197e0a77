// SPDX-License-Identifier: MIT
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "diagnosis/diagnoser.h"
#include "diagnosis/mmae/emmae.h"
#include "diagnosis/mmae/mmae.h"

namespace fdisim::diagnosis {

/// How a bank's model inputs and outputs are read from an Observation.
struct MmaeObservationMap {
  /// Per model input: a surface index (aircraft order), or -1 for the throttle command.
  std::vector<int> input_surface;
  /// Per model output: a sensor channel (0..12 in the order of Diagnoser::target_names' doc:
  /// airspeed, alpha, beta, p, q, r, ax, ay, az, roll, pitch, yaw, altitude) or
  /// kRedundant + i for the i-th redundant sensor, or kBodyVelocity + 0/1/2 for the body
  /// velocity u/v/w derived from the air-data readings (Rupp's outputs y6-y8, Eq. 3.35).
  std::vector<int> output_channel;
  static constexpr int kRedundant = 100;
  static constexpr int kBodyVelocity = 200;
  /// The model's throttle input per unit of throttle command (1: the command itself; the
  /// aircraft's max_thrust_N: Rupp's thrust force f [N], Eq. 3.34).
  double throttle_gain = 1.0;
  /// A prescribed test input the plant adds to a surface's command (the scenario's
  /// test_inputs): amplitude sin(omega (t - start)) from start on. The bank's u is the
  /// commanded input, so it adds them too.
  struct TestInput {
    int surface = 0;
    double amplitude_rad = 0.0;
    double omega_radps = 0.0;
    double start_s = 0.0;
  };
  std::vector<TestInput> test_inputs;
  /// Per model input: what the plant holds while no command has arrived (before the
  /// autopilot's first step, or for the whole run without an autopilot, as in Rupp's open-loop
  /// experiments): the trim deflections and throttle. Empty: the bank waits for commands.
  std::vector<double> held_input;
};

/// u (commands in force, or map.held_input without commands, plus test inputs) and y (sensor
/// readings) of the model; false when there are no commands and no held_input.
bool mmae_input_output(const Observation& in, const MmaeObservationMap& map, Eigen::VectorXd& u,
                       Eigen::VectorXd& y);

/// Maps each bank hypothesis to a target: single failures to their actuator's or sensor's
/// target name, no failure and dual failures to -1.
std::vector<int> hypothesis_targets(const std::vector<Hypothesis>& hypotheses,
                                    const std::vector<int>& actuator_target,
                                    const std::vector<int>& sensor_target);

/// The MMAE bank (Rupp ch. 3) as a simulator diagnoser. Targets: the monitored surfaces, then
/// the monitored sensors (names as the scenario spells them).
class MmaeDiagnoser final : public Diagnoser {
 public:
  /// `target_names` lists monitored actuators then sensors, in params.monitored_* order.
  MmaeDiagnoser(Mmae::Params params, MmaeObservationMap map, std::vector<std::string> target_names);
  /// Its targets (as given) and signals, from the params alone.
  static DiagnoserNames names(const Mmae::Params& params, std::vector<std::string> target_names);
  const std::vector<std::string>& target_names() const override { return targets_; }
  const std::vector<std::string>& signal_names() const override { return signals_; }
  void step(const Observation& in, Verdict& out) override;
  const Mmae& bank() const { return bank_; }

 private:
  Mmae bank_;
  MmaeObservationMap map_;
  std::vector<std::string> targets_, signals_;
  std::vector<int> hypothesis_target_;
  Mmae::Input input_;
};

/// The EMMAE bank (Rupp ch. 4) as a simulator diagnoser; signals add each hypothesis's
/// parameter estimate (stuck position [rad] or failed sensor output [SI]).
class EmmaeDiagnoser final : public Diagnoser {
 public:
  EmmaeDiagnoser(Emmae::Params params, MmaeObservationMap map,
                 std::vector<std::string> target_names);
  static DiagnoserNames names(const Emmae::Params& params, std::vector<std::string> target_names);
  const std::vector<std::string>& target_names() const override { return targets_; }
  const std::vector<std::string>& signal_names() const override { return signals_; }
  void step(const Observation& in, Verdict& out) override;
  const Emmae& bank() const { return bank_; }

 private:
  Emmae bank_;
  MmaeObservationMap map_;
  std::vector<std::string> targets_, signals_;
  std::vector<int> hypothesis_target_;
  Emmae::Input input_;
};

/// Signal names of a bank with ':' replaced by '_' (CSV- and gnuplot-friendly).
std::vector<std::string> csv_signal_names(const std::vector<std::string>& names);

}  // namespace fdisim::diagnosis
