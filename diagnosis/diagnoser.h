// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "model/surface_vector.h"

// The step contract every FDI scheme offers the simulator (and a user's own scheme: see
// docs/EXTENDING.md). Plain data in, plain data out; no middleware.
namespace fdisim::diagnosis {

inline constexpr int kMaxRedundantSensors = 8;

/// What a diagnoser sees at one of its steps k: the sensor readings of step k, the actuator
/// commands the autopilot issued at its latest step before k (applied by the plant over the
/// last interval), and the surface positions at step k (the plant's, standing in for surface
/// position sensors). Excitation a scheme injects is not in `command_rad`: it knows its own.
struct Observation {
  std::int64_t step = 0;  ///< base step k [-]
  double t_s = 0.0;       ///< k * dt [s]

  Eigen::Vector3d gyro_B_radps = Eigen::Vector3d::Zero();  ///< p, q, r [rad/s]
  Eigen::Vector3d accel_B_mps2 = Eigen::Vector3d::Zero();  ///< specific force [m/s^2]
  double airspeed_mps = 0.0;
  double alpha_rad = 0.0;
  double beta_rad = 0.0;
  Eigen::Vector3d euler_rad = Eigen::Vector3d::Zero();  ///< roll, pitch, yaw (3-2-1) [rad]
  double altitude_m = 0.0;
  /// Redundant sensors in the scenario's order (components.sensors.extra), SI units.
  int redundant_count = 0;
  std::array<double, kMaxRedundantSensors> redundant{};

  bool has_commands = false;         ///< false before the autopilot's first step or without one
  model::SurfaceVector command_rad;  ///< [rad], aircraft surface order
  double throttle_cmd = 0.0;         ///< [0, 1]
  bool has_deflections = false;
  model::SurfaceVector deflection_rad;  ///< [rad], aircraft surface order
  double throttle = 0.0;
};

/// What a diagnoser says at its step. Targets are indices into Diagnoser::target_names().
struct Verdict {
  bool fault_detected = false;
  int isolated = -1;            ///< the target declared faulty, -1 none
  int under_test = -1;          ///< the target under active test, -1 none
  int excite_surface = -1;      ///< surface (aircraft order) to excite until the next step, -1 none
  double excitation_rad = 0.0;  ///< added to that surface's command [rad]
  std::vector<double> signals;  ///< one per signal_names() entry
};

/// What a diagnoser can say: its target_names() and signal_names(). Each scheme computes them
/// from its Params alone (a static names()), so the recorder, the scorer and the dataflow learn
/// them without building the scheme.
struct DiagnoserNames {
  std::vector<std::string> targets;
  std::vector<std::string> signals;
};

/// A fault detection and isolation scheme stepped at a fixed rate.
class Diagnoser {
 public:
  virtual ~Diagnoser() = default;
  /// What it can isolate: surface names of the aircraft file and/or sensor channel names
  /// (airspeed, alpha, beta, p, q, r, ax, ay, az, roll, pitch, yaw, altitude, or a redundant
  /// sensor's name). Scoring compares these with the scenario's fault targets.
  virtual const std::vector<std::string>& target_names() const = 0;
  /// Names of the scheme's signals (recorded as CSV columns), fixed at construction.
  virtual const std::vector<std::string>& signal_names() const = 0;
  /// One step; `out.signals` has signal_names().size() entries afterwards.
  virtual void step(const Observation& in, Verdict& out) = 0;
};

}  // namespace fdisim::diagnosis
