// SPDX-License-Identifier: MIT
#pragma once

// Closed loop for the SFDI experiments, no middleware: turbulent plant -> SensorSuite ->
// (additive sensor fault) -> Autopilot, with the SfdiObserver sampling every `divider` base
// steps. AircraftPlant takes only a constant wind, so the harness integrates the airframe
// itself: the plant's Actuator and rk4_step with AircraftModel::derivative and the wind of
// WindModel (Dryden turbulence) held over each base step, the same order of operations as
// AircraftPlant::step. The turbulence angular rates p_g, q_g, r_g are not applied (the model
// has no input for them).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "control/autopilot.h"
#include "control/autopilot_setup.h"
#include "diagnosis/sfdi/decimator.h"
#include "diagnosis/sfdi/sfdi_observer.h"
#include "diagnosis/sfdi/weight_tuner.h"
#include "model/trim.h"
#include "model/wind_model.h"
#include "numerics/random.h"
#include "numerics/units.h"
#include "plant/actuator.h"
#include "plant/aircraft_plant.h"
#include "plant/sensor_suite.h"
#include "tests/support/smac_aircraft.h"

namespace fdisim::sfdi_test {

namespace sfdi = diagnosis::sfdi;

using fdisim::numerics::kDegToRad;

/// An additive sensor fault on one channel of y (SFDI Eq. 5 order): step (bias) of
/// `amplitude` or drift of `amplitude` per second from start_s on.
struct SensorFault {
  int channel = 3;
  bool drift = false;
  double amplitude = 5.0 * kDegToRad;  ///< [unit] or [unit/s]
  double start_s = 60.0;
  std::string name;
};

struct RunSetup {
  double airspeed_mps = 30.0;
  double altitude_m = 100.0;
  std::int64_t dt_ns = 5'000'000;  ///< base step
  int divider = 20;                ///< observer every 20 base steps: 0.1 s
  double duration_s = 100.0;
  std::uint64_t seed = 1;
  bool noise = true;
  bool turbulence = true;
  /// W20 of the Dryden low-altitude model [m/s]; 7.7 light, 15.4 moderate (MIL-F-8785C).
  double turbulence_w20_mps = 7.7;
  /// Feed the observer the mean of each period's base-rate samples (sfdi::Decimator) instead
  /// of the sample at the period's end.
  bool decimate = true;
  std::optional<SensorFault> fault;
  sfdi::SfdiObserver::Params observer;  ///< aircraft and trim filled in by the harness
  /// Called after every observer step (t_s, observer output).
  std::function<void(double, const sfdi::SfdiObserver::Output&)> on_observer_step;
};

struct RunResult {
  bool detected = false;
  double detection_time_s = std::numeric_limits<double>::quiet_NaN();
  int first_isolated = -1;  ///< isolation at the moment of detection
  int isolated = -1;        ///< isolation at the end of the run
  /// When the isolation last changed to its final value (the isolation delay's end).
  double isolation_time_s = std::numeric_limits<double>::quiet_NaN();
  bool false_alarm = false;          ///< detected before the fault (or at all, fault-free)
  std::int64_t detection_step = -1;  ///< base step of the detection
  /// When the observer reported divergence (NaN: never).
  double diverged_time_s = std::numeric_limits<double>::quiet_NaN();
  sfdi::WeightTuner tuner;  ///< the filtered residuals after warm-up (for threshold tuning)
  std::int64_t observer_steps = 0;
};

/// The margin of the exact Eq. (10) solution, L_i = margin / max |r_bar_i| (head room for
/// flights not seen in tuning).
inline constexpr double kTuningMargin = 0.8;

/// The experiments' common setup: 30 m/s at 100 m, light Dryden turbulence, 5 % error on the
/// diagnoser's derivatives, SMAC-FDI Table 1 sensor noise.
inline RunSetup default_setup() {
  RunSetup s;
  s.observer.model_uncertainty = 0.05;
  // The phase-1 design, kept for comparison: Eq. (5) outputs only, no turbulence in the gain
  // design (this harness applies no turbulence rates). The simulator's kind uses both.
  s.observer.attitude_aiding = false;
  s.observer.design_turbulence.enabled = false;
  // Phase 1 also had the airspeed integrator at T = 8 s (the default is 0.5 s since phase 4;
  // integrator_std = sigma sqrt(dt) / T) and isolated to the first completed run.
  s.observer.gain = sfdi::default_gain_design(s.observer.dt_s);
  s.observer.gain.integrator_std[0] *= 0.5 / 8.0;
  s.observer.isolate_largest_exceeding = false;
  return s;
}

/// Observer parameters the experiments share: the SMAC aircraft, trim at the run's speed.
inline sfdi::SfdiObserver::Params observer_params(const RunSetup& s) {
  sfdi::SfdiObserver::Params p = s.observer;
  p.aircraft = testing::smac_aircraft();
  p.trim = model::TrimRequest{s.airspeed_mps, s.altitude_m, 0.0};
  p.dt_s = static_cast<double>(s.dt_ns * s.divider) * 1e-9;
  return p;
}

inline double fault_value(const SensorFault& f, double t_s) {
  if (t_s < f.start_s) return 0.0;
  return f.drift ? f.amplitude * (t_s - f.start_s) : f.amplitude;
}

inline void add_to_channel(model::SensorReadings& r, int channel, double value) {
  switch (channel) {
    case 0:
      r.airspeed_mps += value;
      break;
    case 1:
      r.alpha_rad += value;
      break;
    case 2:
      r.beta_rad += value;
      break;
    case 3:
    case 4:
    case 5:
      r.gyro_B_radps[channel - 3] += value;
      break;
    default:
      r.accel_B_mps2[channel - 6] += value;
      break;
  }
}

/// One closed-loop flight with the observer; the observer's decision is armed after its
/// warm-up (Params::warmup_steps).
inline RunResult run(const RunSetup& s) {
  const model::AircraftParams aircraft = testing::smac_aircraft();
  const model::AircraftModel model(aircraft);
  const model::TrimPoint trim =
      model::trim_straight_and_level(model, model::TrimRequest{s.airspeed_mps, s.altitude_m, 0.0});
  const double dt_s = static_cast<double>(s.dt_ns) * 1e-9;
  const int n = static_cast<int>(aircraft.surfaces.size());

  std::vector<plant::Actuator> actuators;
  for (int i = 0; i < n; ++i) {
    actuators.emplace_back(aircraft.surfaces[static_cast<std::size_t>(i)], dt_s,
                           trim.deflection_rad[i]);
  }
  const double throttle_gain = 1.0 - std::exp(-dt_s / aircraft.thrust.time_constant_s);

  model::WindParams wp;
  wp.dt_ns = s.dt_ns;
  wp.seed = numerics::derive_seed(s.seed, "wind");
  wp.dryden.enabled = s.turbulence;
  wp.dryden.wind_speed_20ft_mps = s.turbulence_w20_mps;
  wp.dryden.wingspan_m = aircraft.span_m;
  model::WindModel wind(wp);

  plant::SensorSuite sensors(plant::SensorSuite::Params{s.noise, model::SensorNoise{},
                                                        numerics::derive_seed(s.seed, "sensors")});
  control::Autopilot autopilot(control::autopilot_params_at_trim(
      aircraft, trim, control::AutopilotReference{s.airspeed_mps, s.altitude_m, 0.0}, dt_s));
  sfdi::SfdiObserver observer(observer_params(s));
  sfdi::Decimator decimator(s.divider);

  plant::AircraftPlant::Output truth;
  truth.state = trim.state;
  truth.deflection_rad = trim.deflection_rad;
  truth.throttle = trim.throttle;
  truth.effectiveness = model::SurfaceVector::Ones(n);
  Eigen::Vector3d wind_N = wind.step(0, s.altitude_m, s.airspeed_mps, trim.state.q_NB).wind_N_mps;

  RunResult result;
  const std::int64_t steps = static_cast<std::int64_t>(std::llround(s.duration_s / dt_s));
  control::Autopilot::Output command;
  for (std::int64_t k = 0; k <= steps; ++k) {
    const double t_s = static_cast<double>(k * s.dt_ns) * 1e-9;
    if (k > 0) {
      // Plant: actuators then RK4 over [t_{k-1}, t_k] with the wind of t_{k-1} held.
      const model::SurfaceVector d_prev = truth.deflection_rad;
      const double th_prev = truth.throttle;
      for (int i = 0; i < n; ++i) {
        actuators[static_cast<std::size_t>(i)].step(command.command_rad[i]);
        truth.deflection_rad[i] = actuators[static_cast<std::size_t>(i)].position();
      }
      truth.throttle = std::clamp(
          th_prev + throttle_gain * (std::clamp(command.throttle_cmd, 0.0, 1.0) - th_prev), 0.0,
          1.0);
      model::ControlState u;
      u.effectiveness = truth.effectiveness;
      auto f = [&](const model::RigidBodyState& x, double tau) {
        u.deflection_rad = (1.0 - tau) * d_prev + tau * truth.deflection_rad;
        u.throttle = (1.0 - tau) * th_prev + tau * truth.throttle;
        return model.derivative(x, u, wind_N);
      };
      truth.state = plant::rk4_step(truth.state, dt_s, f);
      wind_N = wind.step(k, -truth.state.position_N_m.z(), truth.air.airspeed_mps, truth.state.q_NB)
                   .wind_N_mps;
    }
    truth.step = k;
    {
      model::ControlState u;
      u.deflection_rad = truth.deflection_rad;
      u.throttle = truth.throttle;
      u.effectiveness = truth.effectiveness;
      truth.air = model.air_data(truth.state, wind_N);
      truth.specific_force_B_mps2 =
          model.specific_force_B(model.forces_moments(truth.state, u, truth.air));
      truth.euler_rad = model::euler_321_rad(truth.state.q_NB);
    }
    model::SensorReadings readings = sensors.step(truth);
    if (s.fault) add_to_channel(readings, s.fault->channel, fault_value(*s.fault, t_s));

    control::AutopilotMeasurement y;
    y.omega_B_radps = readings.gyro_B_radps;
    y.euler_rad = readings.euler_rad;
    y.airspeed_mps = readings.airspeed_mps;
    y.altitude_m = readings.altitude_m;
    y.beta_rad = readings.beta_rad;
    command = autopilot.step(y);

    sfdi::SfdiObserver::Input sample;
    sample.y_m = sfdi::measured_outputs(readings);
    sample.deflection_rad = truth.deflection_rad;  // measured surface positions
    sample.throttle = truth.throttle;
    const bool due = s.decimate ? (k > 0 && decimator.add(sample)) : k % s.divider == 0;
    if (due) {
      const sfdi::SfdiObserver::Output& o = observer.step(s.decimate ? decimator.output() : sample);
      ++result.observer_steps;
      if (o.steps > observer.params().warmup_steps) result.tuner.add(o.filtered);
      if (o.fault_detected && !result.detected) {
        result.detected = true;
        result.detection_time_s = t_s;
        result.detection_step = k;
        result.first_isolated = o.isolated;
        result.false_alarm = !s.fault || t_s < s.fault->start_s;
      }
      if (o.fault_detected && o.isolated != result.isolated) {
        result.isolated = o.isolated;
        result.isolation_time_s = t_s;
      }
      if (o.diverged && std::isnan(result.diverged_time_s)) result.diverged_time_s = t_s;
      if (s.on_observer_step) s.on_observer_step(t_s, o);
    }
  }
  return result;
}

/// Base step at which a fault starting at start_s first acts (t_k >= start_s).
inline std::int64_t fault_start_step(const RunSetup& s, double start_s) {
  const std::int64_t start_ns = std::llround(start_s * 1e9);
  return (start_ns + s.dt_ns - 1) / s.dt_ns;
}

/// Detection delay in integer nanoseconds (no floating-point time arithmetic).
inline std::int64_t detection_delay_ns(const RunSetup& s, const RunResult& r) {
  return (r.detection_step - fault_start_step(s, s.fault->start_s)) * s.dt_ns;
}

/// Threshold tuning of SFDI Sec. 5.1 on fault-free runs: one per seed, of duration_s each,
/// with the run setup's turbulence, noise and model uncertainty; Eq. (10) solved exactly.
inline sfdi::SfdiWeights tune(RunSetup s, const std::vector<std::uint64_t>& seeds, double margin,
                              sfdi::WeightTuner* all = nullptr) {
  s.fault.reset();
  sfdi::WeightTuner tuner;
  for (std::uint64_t seed : seeds) {
    s.seed = seed;
    tuner.merge(run(s).tuner);
  }
  if (all != nullptr) *all = tuner;
  return tuner.solve(margin);
}

/// The fifteen faults: Table 4 (twelve) and the three air-data bias steps.
inline std::vector<SensorFault> table4_faults(double start_s) {
  std::vector<SensorFault> f;
  const char* names[] = {"V", "alpha", "beta", "p", "q", "r", "ax", "ay", "az"};
  for (int c = 3; c < 6; ++c) {
    f.push_back({c, false, 5.0 * kDegToRad, start_s, std::string(names[c]) + "-step"});
    f.push_back({c, true, 5.0 * kDegToRad, start_s, std::string(names[c]) + "-drift"});
  }
  for (int c = 6; c < 9; ++c) {
    f.push_back({c, false, 5.0, start_s, std::string(names[c]) + "-step"});
    f.push_back({c, true, 2.0, start_s, std::string(names[c]) + "-drift"});
  }
  f.push_back({0, false, 10.0, start_s, "V-step"});  // 2 sigma of the pitot noise
  f.push_back({1, false, 3.0 * kDegToRad, start_s, "alpha-step"});
  f.push_back({2, false, 3.0 * kDegToRad, start_s, "beta-step"});
  return f;
}

/// SFDI Table 4 detection delays [s], in table4_faults() order (NaN: not in the table).
inline double paper_delay_s(const std::string& name) {
  const std::pair<const char*, double> t[] = {
      {"p-step", 4.5},  {"p-drift", 2.8},  {"q-step", 1.1},  {"q-drift", 2.9},
      {"r-step", 1.3},  {"r-drift", 1.7},  {"ax-step", 6.5}, {"ax-drift", 6.2},
      {"ay-step", 6.5}, {"ay-drift", 6.1}, {"az-step", 3.6}, {"az-drift", 4.5}};
  for (const auto& e : t) {
    if (name == e.first) return e.second;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

/// Fig. 6 of SFDI Sec. 4.1: a 5 deg/s step on p at t = 10 s, the run against the same run
/// without the fault (same seed), so that only the fault's effect remains. z_j = rms over
/// [10, 20] s of the change in residual j, in the residual's unit. coupling = the larger of
/// z_q and z_r (same unit as p) over z_p: how much of the gyro fault lands on the other gyro
/// residuals.
struct CouplingResult {
  sfdi::OutputVector z = sfdi::OutputVector::Zero();
  double coupling = 0.0;
};

inline CouplingResult coupling(
    RunSetup s, const std::function<void(double, const sfdi::SfdiObserver::Output&)>& trace = {}) {
  constexpr int kP = 3;
  s.duration_s = 20.0;
  s.observer.warmup_steps = 0;
  std::vector<sfdi::OutputVector> clean, faulty;
  s.fault.reset();
  s.on_observer_step = [&](double t, const sfdi::SfdiObserver::Output& o) {
    if (t >= 10.0) clean.push_back(o.residual);
  };
  run(s);
  s.fault = SensorFault{kP, false, 5.0 * kDegToRad, 10.0, "p-step"};
  s.on_observer_step = [&](double t, const sfdi::SfdiObserver::Output& o) {
    if (t >= 10.0) faulty.push_back(o.residual);
    if (trace) trace(t, o);
  };
  run(s);
  sfdi::OutputVector change = sfdi::OutputVector::Zero();
  for (std::size_t k = 0; k < clean.size() && k < faulty.size(); ++k) {
    change += (faulty[k] - clean[k]).cwiseAbs2();
  }
  CouplingResult c;
  const double n = static_cast<double>(std::min(clean.size(), faulty.size()));
  c.z = (change / n).cwiseSqrt();
  c.coupling = std::max(c.z[kP + 1], c.z[kP + 2]) / c.z[kP];
  return c;
}

}  // namespace fdisim::sfdi_test
