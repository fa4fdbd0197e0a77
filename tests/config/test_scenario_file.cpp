// SPDX-License-Identifier: MIT
// The scenario file: the shipped scenarios and test fixtures, bad inputs (tests/config/bad), and
// to_yaml.
#include <catch2/catch.hpp>

#include "tests/support/scenario_error.h"

#include "tests/support/scenario_files.h"
#include "tests/support/temp_dir.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "config/config_error.h"
#include "config/scenario.h"
#include "numerics/units.h"

using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using fdisim::config::ConfigError;
using fdisim::config::kNever;
using fdisim::config::load_scenario;
using fdisim::config::Scenario;
using fdisim::config::to_yaml;
using fdisim::testing::scenario_file;

namespace {

const std::string kSource = FDISIM_SOURCE_DIR;
std::string deployed(const std::string& name) { return kSource + "/deploy/scenarios/" + name; }
std::string bad(const std::string& name) { return kSource + "/tests/config/bad/" + name; }

using fdisim::numerics::kDegToRad;

using fdisim::testing::scenario_error;

// Checks that the error names the file, the line and the key, and says what it says.
void check_error(const std::string& fixture, int line, const std::string& key,
                 const std::string& message_part) {
  const ConfigError e = scenario_error(bad(fixture));
  INFO(e.what());
  CHECK(e.file() == bad(fixture));
  CHECK(e.line() == line);
  CHECK(e.key() == key);
  CHECK_THAT(e.what(), StartsWith(bad(fixture) + ":" + std::to_string(line) + ":"));
  CHECK_THAT(e.what(), Contains(key + ": "));
  CHECK_THAT(e.message(), Contains(message_part));
}

using fdisim::testing::TempDir;

void check_same(const Scenario& a, const Scenario& b) {
  CHECK(a.name == b.name);
  CHECK(a.dt_ns == b.dt_ns);
  CHECK(a.duration_ns == b.duration_ns);
  CHECK(a.seed == b.seed);
  CHECK(a.trim.airspeed_mps == b.trim.airspeed_mps);
  CHECK(a.trim.altitude_m == b.trim.altitude_m);
  CHECK(a.trim.heading_rad == b.trim.heading_rad);
  CHECK(a.plant.substeps == b.plant.substeps);
  CHECK(a.sensors.enabled == b.sensors.enabled);
  CHECK(a.sensors.rate_divider == b.sensors.rate_divider);
  CHECK(a.sensors.noise == b.sensors.noise);
  CHECK(a.sensors.sigma.gyro_radps == b.sensors.sigma.gyro_radps);
  CHECK(a.sensors.sigma.accel_mps2 == b.sensors.sigma.accel_mps2);
  CHECK(a.sensors.sigma.airspeed_mps == b.sensors.sigma.airspeed_mps);
  CHECK(a.sensors.sigma.alpha_rad == b.sensors.sigma.alpha_rad);
  CHECK(a.sensors.sigma.beta_rad == b.sensors.sigma.beta_rad);
  CHECK(a.sensors.sigma.attitude_rad == b.sensors.sigma.attitude_rad);
  CHECK(a.sensors.sigma.altitude_m == b.sensors.sigma.altitude_m);
  CHECK(a.autopilot.gains_given == b.autopilot.gains_given);
  CHECK(a.autopilot.gains.k_yaw_rate == b.autopilot.gains.k_yaw_rate);
  CHECK(a.autopilot.gains.k_lateral_accel == b.autopilot.gains.k_lateral_accel);
  CHECK(a.autopilot.gains.tau_lateral_accel_s == b.autopilot.gains.tau_lateral_accel_s);
  REQUIRE(a.sensors.extra.size() == b.sensors.extra.size());
  for (std::size_t i = 0; i < a.sensors.extra.size(); ++i) {
    CHECK(a.sensors.extra[i].name == b.sensors.extra[i].name);
    CHECK(a.sensors.extra[i].channel == b.sensors.extra[i].channel);
    CHECK(a.sensors.extra[i].sigma == b.sensors.extra[i].sigma);
  }
  CHECK(a.autopilot.enabled == b.autopilot.enabled);
  CHECK(a.autopilot.rate_divider == b.autopilot.rate_divider);
  CHECK(a.autopilot.reference_given == b.autopilot.reference_given);
  CHECK(a.autopilot.reference.airspeed_mps == b.autopilot.reference.airspeed_mps);
  CHECK(a.autopilot.reference.altitude_m == b.autopilot.reference.altitude_m);
  CHECK(a.autopilot.reference.heading_rad == b.autopilot.reference.heading_rad);
  CHECK(a.wind.enabled == b.wind.enabled);
  CHECK(a.wind.constant_N_mps == b.wind.constant_N_mps);
  REQUIRE(a.wind.dryden.has_value() == b.wind.dryden.has_value());
  if (a.wind.dryden) {
    CHECK_FALSE(b.wind.dryden->intensity);  // resolved to its W20
    CHECK(a.wind.dryden->wind_speed_20ft_mps == b.wind.dryden->wind_speed_20ft_mps);
    CHECK(a.wind.dryden->sigma_mps == b.wind.dryden->sigma_mps);
    CHECK(a.wind.dryden->scale_length_m == b.wind.dryden->scale_length_m);
  }
  REQUIRE(a.wind.gusts.size() == b.wind.gusts.size());
  for (std::size_t i = 0; i < a.wind.gusts.size(); ++i) {
    CHECK(a.wind.gusts[i].amplitude_mps == b.wind.gusts[i].amplitude_mps);
    CHECK(a.wind.gusts[i].length_m == b.wind.gusts[i].length_m);
    CHECK(a.wind.gusts[i].start_ns == b.wind.gusts[i].start_ns);
    CHECK(a.wind.gusts[i].frame == b.wind.gusts[i].frame);
    CHECK(a.wind.gusts[i].shape == b.wind.gusts[i].shape);
  }
  CHECK(a.recorder.enabled == b.recorder.enabled);
  CHECK(a.recorder.rate_divider == b.recorder.rate_divider);
  REQUIRE(a.faults.size() == b.faults.size());
  for (std::size_t i = 0; i < a.faults.size(); ++i) {
    CHECK(a.faults[i].surface == b.faults[i].surface);
    CHECK(a.faults[i].surface_fault.kind == b.faults[i].surface_fault.kind);
    CHECK(a.faults[i].sensor_fault.kind == b.faults[i].sensor_fault.kind);
    CHECK(a.faults[i].surface_fault.angle_rad == b.faults[i].surface_fault.angle_rad);
    CHECK(a.faults[i].surface_fault.to == b.faults[i].surface_fault.to);
    CHECK(a.faults[i].surface_fault.factor == b.faults[i].surface_fault.factor);
    CHECK(a.faults[i].surface_fault.waveform == b.faults[i].surface_fault.waveform);
    CHECK(a.faults[i].surface_fault.amplitude_rad == b.faults[i].surface_fault.amplitude_rad);
    CHECK(a.faults[i].surface_fault.period_ns == b.faults[i].surface_fault.period_ns);
    CHECK(a.faults[i].surface_fault.offset_rad == b.faults[i].surface_fault.offset_rad);
    CHECK(a.faults[i].sensor == b.faults[i].sensor);
    CHECK(a.faults[i].sensor_fault.value == b.faults[i].sensor_fault.value);
    CHECK(a.faults[i].sensor_fault.rate_per_s == b.faults[i].sensor_fault.rate_per_s);
    CHECK(a.faults[i].sensor_fault.sigma == b.faults[i].sensor_fault.sigma);
    CHECK(a.faults[i].sensor_fault.offset == b.faults[i].sensor_fault.offset);
    CHECK(a.faults[i].sensor_fault.amplitude == b.faults[i].sensor_fault.amplitude);
    CHECK(a.faults[i].sensor_fault.omega_radps == b.faults[i].sensor_fault.omega_radps);
    CHECK(a.faults[i].sensor_fault.phase_rad == b.faults[i].sensor_fault.phase_rad);
    CHECK(a.faults[i].sensor_fault.mode == b.faults[i].sensor_fault.mode);
    CHECK(a.faults[i].start_ns == b.faults[i].start_ns);
    CHECK(a.faults[i].end_ns == b.faults[i].end_ns);
  }
  const auto& x = a.aircraft;
  const auto& y = b.aircraft;
  CHECK(x.name == y.name);
  CHECK(x.mass_kg == y.mass_kg);
  CHECK(x.inertia_B_kgm2 == y.inertia_B_kgm2);
  CHECK(x.wing_area_m2 == y.wing_area_m2);
  CHECK(x.span_m == y.span_m);
  CHECK(x.chord_m == y.chord_m);
  CHECK(x.air_density_kgpm3 == y.air_density_kgpm3);
  CHECK(x.gravity_mps2 == y.gravity_mps2);
  CHECK(x.force_axes == y.force_axes);
  for (const auto member :
       {&fdisim::model::AircraftParams::CX, &fdisim::model::AircraftParams::CY,
        &fdisim::model::AircraftParams::CZ, &fdisim::model::AircraftParams::Cl,
        &fdisim::model::AircraftParams::Cm, &fdisim::model::AircraftParams::Cn}) {
    const auto& c = x.*member;
    const auto& d = y.*member;
    CHECK(c.constant == d.constant);
    CHECK(c.alpha == d.alpha);
    CHECK(c.alpha2 == d.alpha2);
    CHECK(c.alpha3 == d.alpha3);
    CHECK(c.alpha4 == d.alpha4);
    CHECK(c.beta == d.beta);
    CHECK(c.abs_beta == d.abs_beta);
    CHECK(c.p_hat == d.p_hat);
    CHECK(c.q_hat == d.q_hat);
    CHECK(c.r_hat == d.r_hat);
    CHECK(c.p == d.p);
    CHECK(c.q == d.q);
    CHECK(c.r == d.r);
  }
  CHECK(x.thrust.max_thrust_N == y.thrust.max_thrust_N);
  CHECK(x.thrust.time_constant_s == y.thrust.time_constant_s);
  REQUIRE(x.surfaces.size() == y.surfaces.size());
  for (std::size_t i = 0; i < x.surfaces.size(); ++i) {
    const auto& s = x.surfaces[i];
    const auto& t = y.surfaces[i];
    CHECK(s.name == t.name);
    CHECK(s.group == t.group);
    CHECK((s.dCX == t.dCX && s.dCY == t.dCY && s.dCZ == t.dCZ));
    CHECK((s.dCl == t.dCl && s.dCm == t.dCm && s.dCn == t.dCn));
    CHECK(s.min_rad == t.min_rad);
    CHECK(s.max_rad == t.max_rad);
    CHECK(s.rate_limit_radps == t.rate_limit_radps);
    CHECK(s.time_constant_s == t.time_constant_s);
  }
}

// to_yaml, written out and read back, must give the same scenario and the same text.
void check_round_trip(const Scenario& s) {
  const TempDir dir;
  const std::string text = to_yaml(s);
  INFO(text);
  const Scenario back = load_scenario(dir.write("resolved.yaml", text));
  check_same(s, back);
  CHECK(to_yaml(back) == text);
}

}  // namespace

SCENARIO("The shipped scenarios load with the expected values") {
  GIVEN("straight-and-level") {
    const Scenario s = load_scenario(deployed("straight-and-level.yaml"));
    CHECK(s.name == "straight-and-level");
    CHECK(s.aircraft.name == "smac-fdi");
    CHECK(s.aircraft.surfaces.size() == 5);
    CHECK(s.aircraft.inertia_B_kgm2(0, 2) == 0.5);
    CHECK(s.aircraft.surfaces[4].dCn == 0.0534);
    CHECK(s.aircraft_path == kSource + "/deploy/aircraft/smac-fdi.yaml");
    CHECK(s.dt_ns == 5'000'000);
    CHECK(s.duration_ns == 300'000'000'000);
    CHECK(s.steps() == 60'000);
    CHECK(s.seed == 1);
    CHECK(s.trim.airspeed_mps == 30.0);
    CHECK(s.trim.altitude_m == 100.0);
    CHECK(s.trim.heading_rad == 0.0);
    CHECK(s.plant.substeps == 1);
    CHECK(s.sensors.enabled);
    CHECK(s.sensors.noise);
    CHECK(s.sensors.rate_divider == 1);
    CHECK(s.sensors.sigma.gyro_radps == 0.08);  // SMAC-FDI Table 1 default
    CHECK(s.autopilot.enabled);
    CHECK(s.autopilot.reference_given);
    CHECK(s.autopilot.reference.airspeed_mps == 30.0);
    CHECK(s.recorder.enabled);
    CHECK(s.recorder.rate_divider == 4);
    CHECK(s.faults.empty());
  }
  GIVEN("stuck-elevator") {
    const Scenario s = load_scenario(deployed("stuck-elevator.yaml"));
    CHECK(s.steps() == 60'000);
    CHECK_FALSE(s.autopilot.reference_given);  // follows the trim point
    CHECK(s.autopilot.reference.airspeed_mps == s.trim.airspeed_mps);
    CHECK(s.autopilot.reference.altitude_m == s.trim.altitude_m);
    REQUIRE(s.faults.size() == 1);
    const auto& f = s.faults[0];
    CHECK(f.surface == "elevator1");
    CHECK(f.kind_name() == "stuck");
    CHECK(f.surface_fault.angle_rad == 2.0 * kDegToRad);
    CHECK(f.start_ns == 60'000'000'000);
    CHECK(f.end_ns == 240'000'000'000);
    CHECK(s.step_at_or_after(f.start_ns) == 12'000);
    CHECK(s.step_at_or_after(f.end_ns) == 48'000);
  }
}

SCENARIO("The fault catalogue reads every fault kind with its keys") {
  const Scenario s = load_scenario(deployed("fault-catalogue.yaml"));
  REQUIRE(s.faults.size() == 7);
  const auto& stuck = s.faults[0];
  CHECK(stuck.surface == "aileron1");
  CHECK(stuck.kind_name() == "stuck");
  CHECK(stuck.surface_fault.angle_rad == 1.0 * kDegToRad);
  CHECK(stuck.start_ns == 10'000'000'000);
  CHECK(stuck.end_ns == 40'000'000'000);
  const auto& lock = s.faults[1];
  CHECK(lock.surface == "aileron2");
  CHECK(lock.kind_name() == "lock_in_place");
  CHECK(lock.surface_fault.angle_rad == 0.0);  // unused: it locks where the surface is
  CHECK(s.faults[2].kind_name() == "floating");
  CHECK(s.faults[2].surface == "rudder");
  const auto& loe = s.faults[3];
  CHECK(loe.kind_name() == "loss_of_effectiveness");
  CHECK(loe.surface_fault.factor == 0.3);
  const auto& square = s.faults[4];
  CHECK(square.surface == "elevator2");
  CHECK(square.kind_name() == "oscillating");
  CHECK(fdisim::fields::name_of(square.surface_fault.waveform) == std::string("square"));
  CHECK(square.surface_fault.amplitude_rad == 2.0 * kDegToRad);
  CHECK(square.surface_fault.offset_rad == 2.0 * kDegToRad);
  CHECK(square.surface_fault.period_ns == 4'000'000'000);
  CHECK(square.start_ns == 250'000'000'000);
  CHECK(square.end_ns == 280'000'000'000);
  const auto& hard_over = s.faults[5];
  CHECK(hard_over.kind_name() == "hard_over");
  CHECK(fdisim::fields::name_of(hard_over.surface_fault.to) == std::string("min"));
  const auto& sine = s.faults[6];
  CHECK(fdisim::fields::name_of(sine.surface_fault.waveform) == std::string("sine"));
  CHECK(sine.surface_fault.offset_rad == 0.0);  // default
  CHECK(sine.surface_fault.period_ns == 2'000'000'000);
  // Consecutive faults use different surfaces.
  for (std::size_t i = 1; i < s.faults.size(); ++i) {
    CHECK(s.faults[i].surface != s.faults[i - 1].surface);
  }
}

TEST_CASE("step_at_or_after rounds up to the next base step") {
  Scenario s;
  s.dt_ns = 5'000'000;
  CHECK(s.step_at_or_after(0) == 0);
  CHECK(s.step_at_or_after(1) == 1);
  CHECK(s.step_at_or_after(4'999'999) == 1);
  CHECK(s.step_at_or_after(5'000'000) == 1);
  CHECK(s.step_at_or_after(5'000'001) == 2);
  CHECK(s.step_at_or_after(-1) == 0);
  CHECK(s.step_at_or_after(-5'000'001) == -1);
  CHECK(s.step_at_or_after(kNever) == kNever / 5'000'000 + 1);  // no overflow
}

TEST_CASE("Bad scenarios name the file, the line and the key") {
  SECTION("missing scenario file") {
    const ConfigError e = scenario_error(bad("no-such-scenario.yaml"));
    CHECK(std::string(e.what()) ==
          bad("no-such-scenario.yaml") + ": cannot open file: No such file or directory");
  }
  SECTION("unknown key at the top level") {
    check_error("unknown_key_top.yaml", 8, "descripton", "unknown key 'descripton'");
    CHECK_THAT(scenario_error(bad("unknown_key_top.yaml")).message(),
               Contains("(known keys: name, base, plugins, aircraft, surfaces, base_rate_hz, "
                        "duration_s, seed, initial, "
                        "components, faults, wind, test_inputs, diagnosers, active_diagnoser, "
                        "diagnoser_changes)"));
  }
  SECTION("unknown key in a component") {
    check_error("unknown_key_nested.yaml", 10, "components.sensors.nosie",
                "unknown key 'nosie', did you mean 'noise'? (known keys: rate_divider, noise, "
                "sigma, extra)");
  }
  SECTION("wrong type") {
    check_error("wrong_type.yaml", 12, "components.sensors.noise",
                "expected a boolean (true or false), found 'yes please'");
  }
  SECTION("negative duration") {
    check_error("negative_duration.yaml", 5, "duration_s",
                "expected a number in (0, 1000000], found '-5'");
  }
  SECTION("duration not a whole number of base steps") {
    check_error(
        "duration_not_whole.yaml", 5, "duration_s",
        "expected a whole number of base steps of 0.005 s, found 10.0001 s (2000.02 steps)");
  }
  SECTION("base rate not dividing 1e9") {
    check_error("base_rate.yaml", 6, "base_rate_hz", "expected a rate that divides 1e9 exactly");
  }
  SECTION("zero substeps") {
    check_error("substeps_zero.yaml", 9, "components.plant.substeps",
                "expected an integer in [1, 1000], found '0'");
  }
  SECTION("negative sigma") {
    check_error("sigma_negative.yaml", 13, "components.sensors.sigma.gyro_radps",
                "expected a number >= 0, found '-0.08'");
  }
  SECTION("unknown autopilot gain") {
    check_error("autopilot_gains_unknown.yaml", 12, "components.autopilot.gains.k_yaw_damper",
                "unknown key 'k_yaw_damper'");
  }
  SECTION("negative autopilot gain") {
    check_error("autopilot_gains_negative.yaml", 12, "components.autopilot.gains.k_lateral_accel",
                "expected a number >= 0, found '-0.02'");
  }
  SECTION("missing aircraft file, named relative to the scenario") {
    check_error("missing_aircraft.yaml", 4, "aircraft",
                "cannot open aircraft file '" + bad("no-such-aircraft.yaml") +
                    "' (named relative to the folder of the file that names it): No such file or "
                    "directory");
  }
  SECTION("a bad aircraft file is reported in that file") {
    const ConfigError e = scenario_error(bad("bad_aircraft_scenario.yaml"));
    CHECK(e.file() == bad("not_positive_definite.yaml"));
    CHECK(e.line() == 5);
  }
  SECTION("an error in an inline aircraft names the key path under aircraft") {
    const TempDir dir;
    const std::string path = dir.write("inline.yaml",
                                       "name: inline\n"
                                       "aircraft:\n"
                                       "  name: tiny\n"
                                       "  mass_kg: 0\n"
                                       "duration_s: 1\n");
    const ConfigError e = scenario_error(path);
    CHECK(std::string(e.what()) ==
          path + ":4:12: aircraft.mass_kg: expected a number > 0, found '0'");
  }
  SECTION("unknown component") {
    check_error("unknown_component.yaml", 10, "components.smac-fdi",
                "unknown component 'smac-fdi' (known components: plant, sensors, autopilot, mrac, "
                "recorder)");
  }
  SECTION("unknown surface in a fault") {
    check_error("unknown_surface.yaml", 12, "faults[0].surface",
                "unknown surface 'elevator3' (surfaces of aircraft 'smac-fdi': aileron1, "
                "aileron2, elevator1, elevator2, rudder)");
  }
  SECTION("overlapping faults on one surface") {
    check_error("overlapping_faults.yaml", 14, "faults[2]",
                "this fault on 'elevator1' over [4, end) s overlaps faults[0] (line 12) over "
                "[1, 5) s");
  }
  SECTION("end_s not after start_s") {
    check_error("end_before_start.yaml", 15, "faults[0].end_s",
                "expected end_s > start_s (5), found 5");
  }
  SECTION("unknown fault kind") {
    check_error("fault_unknown_kind.yaml", 12, "faults[1].kind",
                "expected one of: stuck, lock_in_place, floating, hard_over, "
                "loss_of_effectiveness, oscillating, found 'jammed'");
  }
  SECTION("hard_over without to") {
    check_error("fault_hard_over_without_to.yaml", 11, "faults[0]", "missing required key 'to'");
  }
  SECTION("loss_of_effectiveness without factor") {
    check_error("fault_factor_missing.yaml", 11, "faults[0]", "missing required key 'factor'");
  }
  SECTION("factor outside [0, 1)") {
    check_error("fault_factor_out_of_range.yaml", 14, "faults[0].factor",
                "expected a number in [0, 1), found '1.0'");
  }
  SECTION("a key of another fault kind is an unknown key") {
    check_error("fault_key_of_other_kind.yaml", 14, "faults[1].angle_deg",
                "unknown key 'angle_deg' for a fault of kind 'floating' (it belongs to kind "
                "stuck; known keys of floating: surface, kind, start_s, end_s)");
  }
  SECTION("a misspelt fault key") {
    check_error("fault_unknown_key.yaml", 15, "faults[0].ofset_deg",
                "unknown key 'ofset_deg', did you mean 'offset_deg'? (known keys: surface, kind, "
                "waveform, amplitude_deg, period_s, offset_deg, start_s, end_s)");
  }
  SECTION("stuck without angle_deg") {
    check_error("fault_stuck_without_angle.yaml", 11, "faults[0]",
                "missing required key 'angle_deg'");
  }
  SECTION("unknown waveform") {
    check_error("fault_unknown_waveform.yaml", 13, "faults[0].waveform",
                "expected one of: square, sine, found 'triangle'");
  }
  SECTION("an oscillation beyond the surface's limits") {
    check_error("fault_oscillating_beyond_limits.yaml", 14, "faults[0].amplitude_deg",
                "expected offset_deg +- amplitude_deg within the limits of 'rudder' [-25, 25] "
                "deg, found 10 +- 20 deg");
  }
  SECTION("a period shorter than two base steps") {
    check_error("fault_period_too_short.yaml", 15, "faults[0].period_s",
                "expected a period of at least two base steps (0.01 s), found 0.005");
  }
  SECTION("a fault starting before the run") {
    check_error("fault_negative_start.yaml", 13, "faults[0].start_s",
                "expected a number in [0, 1000000], found '-1'");
  }
  SECTION("overlapping faults of different kinds on one surface") {
    check_error("fault_overlap_other_kind.yaml", 12, "faults[1]",
                "this fault on 'aileron1' over [4.995, 8) s overlaps faults[0] (line 11) over "
                "[1, 5) s");
  }
  SECTION("YAML syntax error") {
    const ConfigError e = scenario_error(bad("syntax_error.yaml"));
    INFO(e.what());
    CHECK(e.file() == bad("syntax_error.yaml"));
    CHECK(e.line() >= 11);
    CHECK_THAT(e.what(),
               StartsWith(bad("syntax_error.yaml") + ":" + std::to_string(e.line()) + ":"));
    CHECK_THAT(e.message(), StartsWith("YAML syntax error: "));
  }
}

SCENARIO("to_yaml writes a self-contained scenario that reads back the same") {
  GIVEN("the shipped scenarios") {
    check_round_trip(load_scenario(deployed("straight-and-level.yaml")));
    check_round_trip(load_scenario(deployed("stuck-elevator.yaml")));
    check_round_trip(load_scenario(deployed("fault-catalogue.yaml")));
    check_round_trip(load_scenario(deployed("sensor-faults.yaml")));
    check_round_trip(load_scenario(scenario_file("redundant-gyros")));
    check_round_trip(load_scenario(deployed("wind-dryden.yaml")));
    check_round_trip(load_scenario(scenario_file("wind-gust-sfdi")));
    check_round_trip(load_scenario(scenario_file("rupp-straight-and-level")));
    check_round_trip(load_scenario(scenario_file("rupp-mrac-elevators")));
    check_round_trip(load_scenario(scenario_file("rupp-mmae-redundant")));
  }
  GIVEN("autopilot gains, some given, the rest defaults") {
    const TempDir dir;
    const std::string path = dir.write("gains.yaml",
                                       "name: gains\n"
                                       "aircraft: " +
                                           kSource +
                                           "/deploy/aircraft/smac-fdi.yaml\n"
                                           "duration_s: 20\n"
                                           "seed: 2\n"
                                           "components:\n"
                                           "  plant: {}\n"
                                           "  autopilot: {gains: {k_yaw_rate: 0.0123, "
                                           "k_lateral_accel: 0.03, tau_lateral_accel_s: 0}}\n");
    const Scenario s = load_scenario(path);
    CHECK(s.autopilot.gains_given);
    CHECK(s.autopilot.gains.k_yaw_rate == 0.0123);
    CHECK(s.autopilot.gains.k_lateral_accel == 0.03);
    CHECK(s.autopilot.gains.tau_lateral_accel_s == 0.0);
    CHECK(s.autopilot.gains.ki_sideslip == fdisim::control::AutopilotGains{}.ki_sideslip);
    check_round_trip(s);
    THEN("a scenario without gains writes none") {
      CHECK_THAT(to_yaml(load_scenario(deployed("straight-and-level.yaml"))), !Contains("gains"));
    }
  }
  GIVEN("faults of every kind with values that are not round in binary") {
    const TempDir dir;
    const std::string path = dir.write(
        "kinds.yaml",
        "name: kinds\n"
        "aircraft: " +
            kSource +
            "/deploy/aircraft/smac-fdi.yaml\n"
            "duration_s: 20\n"
            "components: {plant: {}}\n"
            "seed: 3\n"
            "faults:\n"
            "  - {surface: rudder, kind: lock_in_place, start_s: 0.0123}\n"
            "  - {surface: aileron1, kind: floating, start_s: 1.1, end_s: 2.2}\n"
            "  - {surface: aileron1, kind: hard_over, to: min, start_s: 2.2, end_s: 3.3}\n"
            "  - {surface: aileron2, kind: loss_of_effectiveness, factor: 0.1, start_s: 0}\n"
            "  - {surface: elevator1, kind: oscillating, waveform: sine, amplitude_deg: 0.7,\n"
            "     offset_deg: -1.3, period_s: 0.0173, start_s: 4.4, end_s: 5.5}\n"
            "  - {surface: elevator2, kind: oscillating, waveform: square, amplitude_deg: 3,\n"
            "     period_s: 1.7, start_s: 5}\n");
    const Scenario s = load_scenario(path);
    REQUIRE(s.faults.size() == 6);
    CHECK(fdisim::fields::name_of(s.faults[2].surface_fault.to) == std::string("min"));
    CHECK(s.faults[3].surface_fault.factor == 0.1);
    CHECK(s.faults[4].surface_fault.period_ns == 17'300'000);
    CHECK(s.faults[4].surface_fault.offset_rad == -1.3 * kDegToRad);
    CHECK(s.faults[4].surface_fault.amplitude_rad == 0.7 * kDegToRad);
    CHECK(s.faults[5].surface_fault.offset_rad == 0.0);
    check_round_trip(s);
    THEN("each fault is written with its own keys only") {
      const std::string text = to_yaml(s);
      CHECK_THAT(text, Contains("{surface: \"rudder\", kind: lock_in_place, start_s: 0.0123}"));
      CHECK_THAT(text,
                 Contains("{surface: \"aileron1\", kind: floating, start_s: 1.1, end_s: 2.2}"));
      CHECK_THAT(text, Contains("kind: hard_over, to: min,"));
      CHECK_THAT(text, Contains("kind: loss_of_effectiveness, factor: 0.1,"));
      CHECK_THAT(text, Contains("kind: oscillating, waveform: square, amplitude_deg: 3, "
                                "period_s: 1.7, offset_deg: 0, start_s: 5}"));
    }
  }
  GIVEN("a scenario with values that are not round in binary and components left out") {
    const TempDir dir;
    const std::string path = dir.write(
        "odd.yaml",
        "name: odd\n"
        "aircraft: " +
            kSource +
            "/deploy/aircraft/smac-fdi.yaml\n"
            "duration_s: 12.345\n"
            "base_rate_hz: 1000\n"
            "seed: 18446744073709551615\n"
            "initial: {trim: {airspeed_mps: 27.3, altitude_m: 123.4, heading_deg: -17.3}}\n"
            "components:\n"
            "  plant: {substeps: 3}\n"
            "  sensors: {rate_divider: 2, noise: false, sigma: {gyro_radps: 0.011, beta_rad: "
            "0.0}}\n"
            "  autopilot: {rate_divider: 5}\n"
            "faults:\n"
            "  - {surface: rudder, angle_deg: -1.7, start_s: 0.1234567891}\n"
            "  - {surface: aileron2, kind: stuck, angle_deg: 24.9, start_s: 3, end_s: 4.0001}\n"
            "  - {surface: aileron2, angle_deg: 0.3, start_s: 4.0001, end_s: 5}\n");
    const Scenario s = load_scenario(path);
    CHECK_FALSE(s.recorder.enabled);
    CHECK(s.autopilot.reference.heading_rad == s.trim.heading_rad);
    CHECK(s.faults[0].end_ns == kNever);
    CHECK(s.faults[0].start_ns == 123'456'789);
    check_round_trip(s);
  }
  GIVEN("the resolved text") {
    const std::string text = to_yaml(load_scenario(deployed("stuck-elevator.yaml")));
    THEN("it inlines the aircraft and names no path") {
      CHECK_THAT(text, Contains("mass_kg: 25"));
      CHECK_THAT(text, Contains("rate_limit_degps: 200"));
      CHECK_THAT(text, !Contains("smac-fdi.yaml"));
    }
  }
}
