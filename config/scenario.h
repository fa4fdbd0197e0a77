// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "control/autopilot.h"
#include "model/aircraft_params.h"
#include "model/trim.h"
#include "plant/sensor_fault.h"
#include "plant/sensor_suite.h"
#include "plant/surface_fault.h"

namespace fdisim::config {

inline constexpr std::int64_t kNever = std::numeric_limits<std::int64_t>::max();

/// A scheduled fault on one surface or one sensor, times already in integer nanoseconds.
/// Exactly one of `surface` and `sensor` is set. Its kind and the kind's parameters are the
/// plant's own (plant/surface_fault.h, plant/sensor_fault.h), in SI: a kind's parameter is
/// declared once there, and the table (config/fault_fields.h) reads and writes only the ones of
/// its kind. Their target index and steps are set when the plant's faults are built
/// (components/block_params.cpp), from the names and the window here.
struct FaultSpec {
  std::string surface;  ///< surface name, checked against the aircraft; empty for a sensor fault
  /// Sensor fault: a channel name (model::kSensorChannelNames) or a redundant sensor's name.
  std::string sensor;
  /// A surface fault's kind (`stuck` when the file gives none) and parameters.
  plant::SurfaceFault surface_fault;
  /// A sensor fault's kind (the file must give it) and parameters.
  plant::SensorFault sensor_fault;
  std::int64_t start_ns = 0;     ///< [ns]
  std::int64_t end_ns = kNever;  ///< [ns]; kNever: the fault does not end

  bool is_sensor_fault() const { return !sensor.empty(); }
  /// The kind's name in files ("stuck", "bias", ...).
  std::string kind_name() const {
    return is_sensor_fault() ? fields::name_of(sensor_fault.kind)
                             : fields::name_of(surface_fault.kind);
  }
};

/// A redundant sensor (components.sensors.extra).
struct ExtraSensorSpec {
  std::string name;           ///< not a channel name; faults name it
  std::string channel = "p";  ///< one of model::kSensorChannelNames
  double sigma = 0.0;         ///< [SI] (file: channel units); default the channel's sigma
};

/// A discrete 1-cosine gust (wind.gusts), model::GustParams with the start in ns.
struct GustSpec {
  Eigen::Vector3d amplitude_mps = Eigen::Vector3d::Zero();  ///< V_m per axis, in `frame` [m/s]
  Eigen::Vector3d length_m{120.0, 120.0, 80.0};             ///< d_m per axis, > 0 [m]
  std::int64_t start_ns = 0;                                ///< [ns] (file: start_s)
  std::string frame = "body";                               ///< "body" or "ned"
  std::string shape = "ramp_hold";                          ///< "ramp_hold" or "full_cosine"
};

/// MIL-F-8785C 3.7.2.3: the turbulence levels, W20 of 15, 30 and 45 kt.
enum class DrydenIntensity : std::uint8_t { light, moderate, severe };
inline fields::EnumNames<DrydenIntensity> enum_names(DrydenIntensity) {
  using I = DrydenIntensity;
  static constexpr fields::EnumName<I> kNames[] = {
      {I::light, "light"}, {I::moderate, "moderate"}, {I::severe, "severe"}};
  return fields::names_of(kNames);
}
/// W20 of a level [m/s].
inline double wind_speed_20ft_mps(DrydenIntensity level) {
  switch (level) {
    case DrydenIntensity::light:
      return 7.7;
    case DrydenIntensity::moderate:
      return 15.4;
    case DrydenIntensity::severe:
      return 23.2;
  }
  return 15.4;
}

/// wind.dryden: exactly one of intensity, wind_speed_20ft_mps, or sigma_mps with scale_length_m
/// (docs/SCENARIO.md, Wind). Once loaded, an intensity is its W20 and intensity is unset.
struct DrydenSpec {
  std::optional<DrydenIntensity> intensity;
  std::optional<double> wind_speed_20ft_mps;      ///< W20, low-altitude model [m/s]
  std::optional<Eigen::Vector3d> sigma_mps;       ///< explicit sigma_u,v,w [m/s]
  std::optional<Eigen::Vector3d> scale_length_m;  ///< explicit L_u,v,w [m], with sigma_mps
};

/// The wind: section (docs/WIND.md). Absent: still air, no wind model, nothing drawn.
struct WindConfig {
  bool enabled = false;
  Eigen::Vector3d constant_N_mps = Eigen::Vector3d::Zero();  ///< mean wind, NED [m/s]
  std::optional<DrydenSpec> dryden;                          ///< absent: no turbulence
  std::vector<GustSpec> gusts;
};

struct PlantConfig {
  int substeps = 1;  ///< RK4 substeps per base step
};

struct SensorsConfig {
  bool enabled = true;
  int rate_divider = 1;
  bool noise = true;
  model::SensorNoise sigma;            ///< per-channel standard deviations
  std::vector<ExtraSensorSpec> extra;  ///< redundant sensors, at most model::kMaxExtraSensors
};

struct AutopilotConfig {
  bool enabled = true;
  int rate_divider = 1;
  control::AutopilotReference reference;  ///< defaults to the trim point when not given
  bool reference_given = false;
  /// Re-allocate each surface group's demand around a surface the active diagnoser isolated
  /// (docs/SCENARIO.md, Swapping diagnosers); consumes the diagnosis topics, previous step.
  bool reconfigure = false;
  /// The loop gains (docs/SCENARIO.md, Autopilot gains); the defaults of control/autopilot.h
  /// unless the scenario gives `gains` (then written by to_yaml, otherwise left out).
  control::AutopilotGains gains;
  bool gains_given = false;
};

/// The MRAC reconfiguration of one surface group (Rupp ch. 2; docs/SCENARIO.md, MRAC). Absent:
/// no `mrac` component, every surface follows the autopilot.
struct MracConfig {
  bool enabled = false;
  int rate_divider = 1;
  std::string group = "elevator";  ///< surface group it takes over (equal actuation)
  /// Pitch attitude reference r, a deviation from the trim pitch [rad]: hold (r = 0),
  /// step (amplitude from start_s on) or sine (amplitude sin(omega t), Rupp Fig. 17).
  std::string reference = "hold";
  double amplitude_rad = 0.0;
  double start_s = 0.0;
  double omega_radps = 0.1;
  std::vector<double> P_m_roots{-1.0};      ///< reference model poles, Rupp Eq. 2.70
  std::vector<double> Lambda_roots{-10.0};  ///< ASG poles, Rupp Eq. 2.73
  int reduce_order = 2;                     ///< balanced truncation order; 0: full model
  double Gamma = 0.2;                       ///< adaptation gain, every diagonal entry (Eq. 2.75)
  double gamma = 1.0;                       ///< k1 law gain (Eq. 2.59), extended error only
  double initial_error = 0.0;               ///< theta(0) = (1 + initial_error) theta* (Fig. 11)
  bool adapt = true;
  /// The robust modifications (issue 23; control/mrac/mrac.h). These defaults are the
  /// `robust` preset (mrac_presets(), the default); `preset: thesis` turns them all off.
  bool projection = true;          ///< theta onto the box of control/mrac/pitch_design.h
  double projection_margin = 0.5;  ///< that box's widening, times |theta*| (|z_i| for theta1)
  double dead_zone_rad = 0.0;      ///< no adaptation while |epsilon| <= it
  double sigma = 0.0;              ///< sigma-modification towards theta(0)
};

/// The MRAC's presets: the first, `robust`, is what a scenario gets without `preset:`;
/// `thesis` is Rupp's law as chapter 2 gives it (the figure cases name it).
struct MracPreset {
  const char* name;
  const char* doc;
  MracConfig values;
};
const std::vector<MracPreset>& mrac_presets();

struct RecorderConfig {
  bool enabled = true;
  int rate_divider = 4;  ///< record every Nth base step
};

/// A prescribed test input (docs/SCENARIO.md, Test inputs): amplitude sin(omega (t - start))
/// added to one surface's command by the plant from start on (Rupp Sec. 3.5 drives the
/// ailerons with 0.0873 sin t). Deterministic in the step k.
struct TestInputSpec {
  std::string surface;           ///< surface name, checked against the aircraft
  int surface_index = 0;         ///< its index in aircraft order
  double amplitude_rad = 0.0;    ///< [rad] (file: amplitude_deg)
  double frequency_radps = 0.0;  ///< omega [rad/s]
  std::int64_t start_ns = 0;     ///< [ns] (file: start_s)
};

/// The value of a test input at time t [rad]: 0 before its start.
double test_input_rad(const TestInputSpec& input, std::int64_t t_ns);

/// One diagnoser instance of the scenario (docs/SCENARIO.md, Diagnosers). Its kind-specific
/// `params` map is kept as YAML text, read and validated by the kind's reader
/// (config/diagnoser_kinds.h) at load time and again when the diagnoser is built.
struct DiagnoserSpec {
  std::string name;         ///< instance name: topic diagnosis/<name>, diagnosis_<name>.csv
  std::string kind;         ///< a registered kind (smac_fdi, ...)
  int rate_divider = 1;     ///< runs at base steps k with k % rate_divider == 0
  std::string params_yaml;  ///< the params map as YAML text ("{}" when not given)
  /// The file that wrote this entry (the scenario's, or a base's): relative paths in params
  /// (sfdi weights:) are taken from its folder, and the lines below are in it.
  std::string source_file;
  int params_line = 0;  ///< where params began in source_file (for messages)
  int kind_line = 0;    ///< where `kind:` is in source_file (for messages)
  int kind_column = 0;
  /// The diagnoser's own aircraft model (`aircraft:` of its entry: a file or a map, with the
  /// scenario's `surfaces:` clones applied): a model error of its own, never the truth's.
  /// Not given: it models the truth aircraft (has_aircraft false, `aircraft` unused).
  bool has_aircraft = false;
  model::AircraftParams aircraft;
};

/// A redundant copy of a surface (`surfaces:`, Rupp sec. 5.2), applied to the truth aircraft
/// and to every diagnoser's own.
struct SurfaceCloneSpec {
  std::string name;
  std::string clone_of;
  double efficiency = 1.0;
};

/// A scheduled change of the diagnosers taking part (docs/SCENARIO.md, Swapping diagnosers).
struct DiagnoserChangeSpec {
  std::string action;     ///< add, remove or activate
  std::string name;       ///< a diagnoser of `diagnosers:`
  std::int64_t step = 0;  ///< base step it takes effect at: ceil(at_s / dt) rounded up to a
                          ///< multiple of the diagnoser's rate divider (or at_step as given)
};

/// A whole scenario: one struct, read from one YAML file (deploy/scenarios/*.yaml) and its bases.
struct Scenario {
  std::string name;
  std::string source_path;           ///< the scenario file as given
  std::string aircraft_path;         ///< resolved path of the aircraft file
  std::vector<std::string> plugins;  ///< as given in `plugins:` (docs/EXTENDING.md)
  model::AircraftParams aircraft;    ///< the truth, with surface_clones applied
  /// As read; applied to `aircraft` and to each diagnoser's own. Not written by to_yaml (the
  /// aircraft it writes has them).
  std::vector<SurfaceCloneSpec> surface_clones;

  std::int64_t dt_ns = 5'000'000;  ///< base step [ns] (file: base_rate_hz, 1e9 divisible by it)
  std::int64_t duration_ns = 0;    ///< [ns] (file: duration_s)
  std::uint64_t seed = 1;
  model::TrimRequest trim;  ///< initial condition: straight-and-level trim

  PlantConfig plant;
  SensorsConfig sensors;
  AutopilotConfig autopilot;
  MracConfig mrac;
  RecorderConfig recorder;
  std::vector<FaultSpec> faults;
  WindConfig wind;
  std::vector<DiagnoserSpec> diagnosers;   ///< in file order; names unique
  std::vector<TestInputSpec> test_inputs;  ///< empty: none (and not written by to_yaml)
  /// The diagnoser whose verdict counts (excites the plant, drives reconfiguration); empty:
  /// the first diagnoser present at step 0.
  std::string active_diagnoser;
  std::vector<DiagnoserChangeSpec> diagnoser_changes;  ///< ascending step (stable)

  /// Number of base steps after step 0: the run computes steps 0..steps().
  std::int64_t steps() const { return duration_ns / dt_ns; }
  /// First base step at or after t_ns (ceil(t_ns / dt_ns)).
  std::int64_t step_at_or_after(std::int64_t t_ns) const;
};

/// Reads and validates a scenario file, on its `base:` chain if it names one (scenario_base.h),
/// and the aircraft file it names. Relative paths are taken from the folder of the file that
/// wrote them. Throws ConfigError with file, line, key and what was expected.
Scenario load_scenario(const std::string& path);

/// The same for scenario text (e.g. a resolved scenario kept in a campaign database); relative
/// paths in it (base, plugins, diagnoser files) are taken from source_path's folder, and errors
/// name source_path.
Scenario load_scenario_text(const std::string& yaml, const std::string& source_path);

/// Reads and validates an aircraft parameter file (deploy/aircraft/*.yaml).
model::AircraftParams load_aircraft(const std::string& path);

/// The scenario with every default filled in, as YAML (written into the run directory;
/// load_scenario() of this text gives the same Scenario, with the aircraft inlined).
std::string to_yaml(const Scenario& scenario);

}  // namespace fdisim::config
