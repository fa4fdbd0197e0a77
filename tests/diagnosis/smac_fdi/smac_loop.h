// SPDX-License-Identifier: MIT
#pragma once

// The SMAC-FDI closed loop without middleware: AircraftPlant -> SensorSuite -> Autopilot at the
// base rate (200 Hz), SmacFdi every `fdi_divider`-th step on the same sensor sample and the
// autopilot's command of the step before (the framework's previous-step `actuator_commands`
// edge). Its excitation is added to the commands the plant receives from the next step on (the
// plant takes the commands of step k-1, as from the autopilot) and held until the diagnoser's
// next step. Built like components/block_params.cpp does, with the same seeds: with the default
// setup it flies the embedded run of the same scenario bit for bit (test_smac_loop_matches_run),
// so what the tools tune on it carries over to the scenarios.

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "control/autopilot.h"
#include "control/autopilot_setup.h"
#include "diagnosis/smac_fdi/smac_fdi.h"
#include "diagnosis/smac_fdi/smac_fdi_setup.h"
#include "model/trim.h"
#include "numerics/random.h"
#include "numerics/units.h"
#include "plant/aircraft_plant.h"
#include "plant/sensor_suite.h"
#include "tests/support/smac_aircraft.h"

namespace fdisim::testing {

using fdisim::numerics::kDegToRad;
using fdisim::numerics::kPi;

struct SmacLoopSetup {
  double airspeed_mps = 30.0;
  double altitude_m = 100.0;
  std::int64_t dt_ns = 5'000'000;   ///< 200 Hz base rate
  int fdi_divider = 4;              ///< 50 Hz diagnoser
  bool noise = true;                ///< SMAC-FDI Table 1 noise
  model::SensorNoise sensor_noise;  ///< defaults: Table 1
  std::uint64_t seed = 1;
  std::vector<plant::SurfaceFault> faults;
  diagnosis::smac_fdi::ControllerTuning tuning;
  double torque_factor = 0.75;  ///< Sec. 4
  /// Wind in the plant (e.g. dryden_wind()); its dt_ns and seed are set by the loop.
  std::optional<model::WindParams> wind;
  /// The autopilot's gains (a scenario's `components.autopilot.gains`); defaults: autopilot.h.
  control::AutopilotGains autopilot_gains;
  /// The diagnoser sees the autopilot's command of the previous base step, as in the framework.
  /// false: the same step's, as the phase 1-5 tool measurements in the READMEs were made (one
  /// base step fresher than any scenario: the rudder's 2 Hz tuning of phase 5 did not carry
  /// over to the harness because of it).
  bool previous_step_command = true;
  /// Applied last to the diagnoser's parameters (experiments).
  std::function<void(diagnosis::smac_fdi::SmacFdi::Params&)> adjust;
};

/// A stuck fault over [start_s, end_s) in base steps of `dt_ns`.
inline plant::SurfaceFault stuck_fault(int surface, double angle_deg, double start_s, double end_s,
                                       std::int64_t dt_ns = 5'000'000) {
  plant::SurfaceFault f;
  f.surface = surface;
  f.angle_rad = angle_deg * kDegToRad;
  f.start_step = static_cast<std::int64_t>(std::llround(start_s * 1e9)) / dt_ns;
  f.end_step = static_cast<std::int64_t>(std::llround(end_s * 1e9)) / dt_ns;
  return f;
}

/// Dryden turbulence of the smac-fdi-wind scenarios (W20 18.1 m/s: sigma_u,v 2.5 m/s at 100 m).
inline model::WindParams dryden_wind(double wind_speed_20ft_mps = 18.1) {
  model::WindParams w;
  w.dryden.enabled = true;
  w.dryden.wind_speed_20ft_mps = wind_speed_20ft_mps;
  w.dryden.wingspan_m = smac_aircraft().span_m;
  return w;
}

/// The SMAC-FDI paper's Sec. 4 fault sequence (surfaces in smac-fdi.yaml order).
inline std::vector<plant::SurfaceFault> paper_faults() {
  return {stuck_fault(0, 1.0, 10, 40), stuck_fault(1, 1.0, 70, 100), stuck_fault(4, -1.0, 130, 160),
          stuck_fault(2, 2.0, 190, 220), stuck_fault(3, 2.0, 250, 280)};
}

class SmacLoop {
 public:
  explicit SmacLoop(const SmacLoopSetup& setup)
      : setup_(setup),
        aircraft_(smac_aircraft()),
        trim_(model::trim_straight_and_level(
            model::AircraftModel(aircraft_),
            model::TrimRequest{setup.airspeed_mps, setup.altitude_m, 0.0})),
        plant_(plant_params()),
        sensors_(plant::SensorSuite::Params{setup.noise, setup.sensor_noise,
                                            numerics::derive_seed(setup.seed, "sensors")}),
        autopilot_(autopilot_params()),
        fdi_(fdi_params()) {
    excitation_ = model::SurfaceVector::Zero(static_cast<int>(aircraft_.surfaces.size()));
    truth_ = &plant_.initial_output();
    react();
  }

  /// One base step. `forced_excitation` replaces the diagnoser's excitation when given (used
  /// to measure the loop's reaction to delta_s alone).
  void step(const model::SurfaceVector* forced_excitation = nullptr) {
    plant::AircraftPlant::Input in;
    in.command_rad =
        command_.command_rad + (forced_excitation != nullptr ? *forced_excitation : excitation_);
    in.throttle_cmd = command_.throttle_cmd;
    ++k_;
    truth_ = &plant_.step(k_, in);
    react();
  }

  std::int64_t k() const { return k_; }
  double t_s() const { return static_cast<double>(k_ * setup_.dt_ns) * 1e-9; }
  /// True when the diagnoser stepped at the current base step.
  bool fdi_stepped() const { return k_ % setup_.fdi_divider == 0; }
  const plant::AircraftPlant::Output& truth() const { return *truth_; }
  const model::SensorReadings& readings() const { return readings_; }
  const control::Autopilot::Output& command() const { return command_; }
  /// The command the diagnoser was given at its last step (previous_step_command: the
  /// autopilot's of the base step before): what an offline AHE or model must pair with.
  const model::SurfaceVector& fdi_command() const { return fdi_command_; }
  const diagnosis::smac_fdi::SmacFdi& fdi() const { return fdi_; }
  const diagnosis::smac_fdi::SmacFdi::Output& fdi_out() const { return fdi_.last(); }
  const model::AircraftParams& aircraft() const { return aircraft_; }

 private:
  void react() {
    readings_ = sensors_.step(*truth_);
    control::AutopilotMeasurement y;
    y.omega_B_radps = readings_.gyro_B_radps;
    y.euler_rad = readings_.euler_rad;
    y.airspeed_mps = readings_.airspeed_mps;
    y.altitude_m = readings_.altitude_m;
    y.beta_rad = readings_.beta_rad;
    y.accel_B_mps2 = readings_.accel_B_mps2;
    // The framework's diagnoser, at step 0, has no command yet and takes the trim's.
    const model::SurfaceVector previous = k_ == 0 ? trim_.deflection_rad : command_.command_rad;
    command_ = autopilot_.step(y);
    if (k_ % setup_.fdi_divider == 0) {
      diagnosis::smac_fdi::SmacFdi::Input d;
      d.gyro_B_radps = readings_.gyro_B_radps;
      d.air = {readings_.airspeed_mps, readings_.alpha_rad, readings_.beta_rad};
      fdi_command_ = setup_.previous_step_command ? previous : command_.command_rad;
      d.command_rad = fdi_command_;
      d.accel_B_mps2 = readings_.accel_B_mps2;  // the model's sideslip (beta_from_accel)
      excitation_ = fdi_.step(d).excitation_rad;
    }
  }

  plant::AircraftPlant::Params plant_params() const {
    plant::AircraftPlant::Params p;
    p.aircraft = aircraft_;
    p.dt_ns = setup_.dt_ns;
    p.initial_state = trim_.state;
    p.initial_deflection_rad = trim_.deflection_rad;
    p.initial_throttle = trim_.throttle;
    p.faults = setup_.faults;
    if (setup_.wind) {
      p.wind = *setup_.wind;
      p.wind->dt_ns = setup_.dt_ns;
      p.wind->seed = numerics::derive_seed(setup_.seed, "wind");
    }
    return p;
  }

  control::Autopilot::Params autopilot_params() const {
    control::Autopilot::Params p = control::autopilot_params_at_trim(
        aircraft_, trim_, control::AutopilotReference{setup_.airspeed_mps, setup_.altitude_m, 0.0},
        static_cast<double>(setup_.dt_ns) * 1e-9);
    p.gains = setup_.autopilot_gains;
    return p;
  }

  diagnosis::smac_fdi::SmacFdi::Params fdi_params() const {
    diagnosis::smac_fdi::SmacFdi::Params p =
        diagnosis::smac_fdi::smac_fdi_params(aircraft_, setup_.tuning);
    p.dt_s = static_cast<double>(setup_.dt_ns * setup_.fdi_divider) * 1e-9;
    p.residual.model.torque_factor = setup_.torque_factor;
    if (setup_.adjust) setup_.adjust(p);
    return p;
  }

  SmacLoopSetup setup_;
  model::AircraftParams aircraft_;
  model::TrimPoint trim_;
  plant::AircraftPlant plant_;
  plant::SensorSuite sensors_;
  control::Autopilot autopilot_;
  diagnosis::smac_fdi::SmacFdi fdi_;
  const plant::AircraftPlant::Output* truth_ = nullptr;
  model::SensorReadings readings_;
  control::Autopilot::Output command_;
  model::SurfaceVector excitation_;
  model::SurfaceVector fdi_command_;
  std::int64_t k_ = 0;
};

/// Sticks `surface` at its trim angle from the first step: the failed case of the health-test
/// tools (the surface then cannot answer the excitation, and the trim is not disturbed).
inline void stick_at_trim(SmacLoopSetup& setup, int surface) {
  plant::SurfaceFault f;
  f.surface = surface;
  f.angle_rad = SmacLoop(setup).truth().deflection_rad[surface];
  f.start_step = 1;
  setup.faults.push_back(f);
}

}  // namespace fdisim::testing
