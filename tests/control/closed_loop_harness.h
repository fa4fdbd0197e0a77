// SPDX-License-Identifier: MIT
#pragma once

// The smallest closed loop: AircraftPlant -> SensorSuite -> Autopilot -> (next step) plant,
// stepped by hand at the base rate, no middleware. Shared by the closed-loop tests and the
// excitation-lag scratch program.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <vector>

#include "control/autopilot.h"
#include "control/autopilot_setup.h"
#include "model/trim.h"
#include "plant/aircraft_plant.h"
#include "plant/sensor_suite.h"
#include "tests/support/smac_aircraft.h"

namespace fdisim::testing {

inline control::AutopilotMeasurement measurement_of(const model::SensorReadings& r) {
  control::AutopilotMeasurement y;
  y.omega_B_radps = r.gyro_B_radps;
  y.euler_rad = r.euler_rad;
  y.airspeed_mps = r.airspeed_mps;
  y.altitude_m = r.altitude_m;
  y.beta_rad = r.beta_rad;
  return y;
}

struct ClosedLoopSetup {
  double airspeed_mps = 30.0;
  double altitude_m = 100.0;
  std::int64_t dt_ns = 5'000'000;
  bool noise = true;
  std::uint64_t seed = 1;
  std::vector<plant::SurfaceFault> faults;
  control::AutopilotGains gains;
};

/// One closed-loop flight from straight-and-level trim.
class ClosedLoop {
 public:
  explicit ClosedLoop(const ClosedLoopSetup& setup)
      : aircraft_(smac_aircraft()),
        trim_(model::trim_straight_and_level(
            model::AircraftModel(aircraft_),
            model::TrimRequest{setup.airspeed_mps, setup.altitude_m, 0.0})),
        plant_(plant_params(setup)),
        sensors_(plant::SensorSuite::Params{setup.noise, model::SensorNoise{}, setup.seed}),
        autopilot_(autopilot_params(setup)) {
    truth_ = &plant_.initial_output();
    command_ = autopilot_.step(measurement_of(sensors_.step(*truth_)));
  }

  /// Advances one base step: the plant takes the command of the previous step. `excite`
  /// adds to the command the plant receives (SMAC-FDI Eq. 14 excitation, delta_c + delta_s).
  const plant::AircraftPlant::Output& step(const model::SurfaceVector* excitation = nullptr) {
    plant::AircraftPlant::Input in;
    in.command_rad = command_.command_rad;
    if (excitation != nullptr) in.command_rad += *excitation;
    in.throttle_cmd = command_.throttle_cmd;
    ++k_;
    truth_ = &plant_.step(k_, in);
    command_ = autopilot_.step(measurement_of(sensors_.step(*truth_)));
    return *truth_;
  }

  std::int64_t k() const { return k_; }
  const plant::AircraftPlant::Output& truth() const { return *truth_; }
  const control::Autopilot::Output& command() const { return command_; }
  const control::Autopilot& autopilot() const { return autopilot_; }
  const model::TrimPoint& trim() const { return trim_; }
  const model::AircraftParams& aircraft() const { return aircraft_; }

 private:
  control::Autopilot::Params autopilot_params(const ClosedLoopSetup& setup) const {
    control::Autopilot::Params p = control::autopilot_params_at_trim(
        aircraft_, trim_, control::AutopilotReference{setup.airspeed_mps, setup.altitude_m, 0.0},
        static_cast<double>(setup.dt_ns) * 1e-9);
    p.gains = setup.gains;
    return p;
  }

  plant::AircraftPlant::Params plant_params(const ClosedLoopSetup& setup) const {
    plant::AircraftPlant::Params p;
    p.aircraft = aircraft_;
    p.dt_ns = setup.dt_ns;
    p.initial_state = trim_.state;
    p.initial_deflection_rad = trim_.deflection_rad;
    p.initial_throttle = trim_.throttle;
    p.faults = setup.faults;
    return p;
  }

  model::AircraftParams aircraft_;
  model::TrimPoint trim_;
  plant::AircraftPlant plant_;
  plant::SensorSuite sensors_;
  control::Autopilot autopilot_;
  const plant::AircraftPlant::Output* truth_ = nullptr;
  control::Autopilot::Output command_;
  std::int64_t k_ = 0;
};

/// Worst deviations of a flight over a window of steps.
struct FlightEnvelope {
  double max_altitude_error_m = 0.0;
  double max_airspeed_error_mps = 0.0;
  double max_bank_rad = 0.0;
  double max_abs_pitch_rad = 0.0;
  bool departed = false;  ///< left a broad safe envelope at any step (not only in the window)
};

/// Flies `steps` base steps and records the envelope from step `window_start` on.
inline FlightEnvelope fly(ClosedLoop& loop, std::int64_t steps, std::int64_t window_start,
                          double airspeed_ref_mps, double altitude_ref_m) {
  FlightEnvelope e;
  for (std::int64_t i = 0; i < steps; ++i) {
    const plant::AircraftPlant::Output& t = loop.step();
    const double altitude_error = std::abs(-t.state.position_N_m.z() - altitude_ref_m);
    const double airspeed_error = std::abs(t.air.airspeed_mps - airspeed_ref_mps);
    const double bank = std::abs(t.euler_rad.x());
    if (!(altitude_error < 30.0 && airspeed_error < 10.0 && bank < 0.8 &&
          std::abs(t.euler_rad.y()) < 0.6)) {
      e.departed = true;
    }
    if (loop.k() < window_start) continue;
    e.max_altitude_error_m = std::max(e.max_altitude_error_m, altitude_error);
    e.max_airspeed_error_mps = std::max(e.max_airspeed_error_mps, airspeed_error);
    e.max_bank_rad = std::max(e.max_bank_rad, bank);
    e.max_abs_pitch_rad = std::max(e.max_abs_pitch_rad, std::abs(t.euler_rad.y()));
  }
  return e;
}

}  // namespace fdisim::testing
