// SPDX-License-Identifier: MIT
// Each component's output is checked before it is published (components/sample_checks.h): a
// sound sample passes, and each kind of broken one is named by its field.
#include <catch2/catch.hpp>

#include <limits>
#include <stdexcept>

#include "components/msg_convert.h"
#include "components/sample_checks.h"

using Catch::Matchers::Contains;
using namespace fdisim;
using components::checked_count;
using components::first_invalid_field;

namespace {
const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

msg::SensorReadings level_readings() {
  msg::SensorReadings r;
  r.airspeed_mps(30.0);
  r.alpha_rad(0.05);
  r.altitude_m(100.0);
  r.accel_B_mps2()[2] = -9.81;
  return r;
}

components::CommandLimits three_surfaces() { return {{-0.35, -0.35, -0.5}, {0.35, 0.35, 0.5}}; }

msg::ActuatorCommands commands(double c0, double c1, double c2) {
  msg::ActuatorCommands c;
  c.count(3);
  c.command_rad()[0] = c0;
  c.command_rad()[1] = c1;
  c.command_rad()[2] = c2;
  c.throttle_cmd(0.4);
  return c;
}

msg::Diagnosis verdict(int isolated, int under_test, int signal_count) {
  msg::Diagnosis d;
  d.fault_detected(isolated >= 0);
  d.isolated_target(static_cast<std::int16_t>(isolated));
  d.under_test(static_cast<std::int16_t>(under_test));
  d.signal_count(static_cast<std::uint16_t>(signal_count));
  return d;
}
}  // namespace

SCENARIO("sensor readings must be finite") {
  CHECK(first_invalid_field(level_readings()).empty());
  msg::SensorReadings r = level_readings();
  r.gyro_B_radps()[1] = kNaN;
  CHECK_THAT(first_invalid_field(r), Contains("gyro_q_radps") && Contains("not finite"));
  r = level_readings();
  r.altitude_m(-kInf);
  CHECK_THAT(first_invalid_field(r), Contains("altitude_m = -inf"));

  msg::RedundantSensorReadings extra;
  extra.count(2);
  extra.value()[0] = 0.1;
  extra.value()[1] = 0.2;
  extra.value()[2] = kNaN;  // beyond count: not a reading
  CHECK(first_invalid_field(extra).empty());
  extra.value()[1] = kNaN;
  CHECK_THAT(first_invalid_field(extra), Contains("value[1]"));
}

SCENARIO("commands must be finite, one per surface and within each surface's travel") {
  CHECK(first_invalid_field(commands(0.1, -0.35, 0.5), three_surfaces()).empty());
  CHECK_THAT(first_invalid_field(commands(0.1, kNaN, 0.0), three_surfaces()),
             Contains("command_rad[1]") && Contains("not finite"));
  CHECK_THAT(first_invalid_field(commands(0.1, 0.0, 0.6), three_surfaces()),
             Contains("command_rad[2] = 0.6") && Contains("travel"));
  msg::ActuatorCommands short_sample = commands(0.0, 0.0, 0.0);
  short_sample.count(2);
  CHECK_THAT(first_invalid_field(short_sample, three_surfaces()),
             Contains("count = 2") && Contains("3 surfaces"));
  msg::ActuatorCommands throttle = commands(0.0, 0.0, 0.0);
  throttle.throttle_cmd(1.5);
  CHECK_THAT(first_invalid_field(throttle, three_surfaces()), Contains("throttle_cmd = 1.5"));
  WHEN("a producer commands some surfaces only (MRAC its group)") {
    // Surface 0 is not its own: a zero there is no command, wherever its travel lies.
    const components::CommandLimits offset{{0.1, -0.35, -0.5}, {0.3, 0.35, 0.5}};
    CHECK(first_invalid_field(commands(0.0, 0.2, 0.2), offset, {1, 2}).empty());
    CHECK_FALSE(first_invalid_field(commands(0.0, 0.2, 0.2), offset).empty());
  }
}

SCENARIO("a diagnosis names a target of its diagnoser or none, and carries its own signals") {
  const std::vector<std::string> signals{"residual", "threshold"};
  CHECK(first_invalid_field(verdict(-1, -1, 2), 3, signals).empty());
  CHECK(first_invalid_field(verdict(2, 0, 2), 3, signals).empty());
  CHECK_THAT(first_invalid_field(verdict(3, -1, 2), 3, signals),
             Contains("isolated_target = 3") && Contains("3 targets"));
  CHECK_THAT(first_invalid_field(verdict(-2, -1, 2), 3, signals), Contains("isolated_target"));
  CHECK_THAT(first_invalid_field(verdict(-1, 7, 2), 3, signals), Contains("under_test = 7"));
  CHECK_THAT(first_invalid_field(verdict(-1, -1, 1), 3, signals),
             Contains("signal_count = 1") && Contains("2 signals"));
  msg::Diagnosis d = verdict(-1, -1, 2);
  d.signals()[0] = kNaN;  // "no value at this step"
  CHECK(first_invalid_field(d, 3, signals).empty());
  d.signals()[1] = kInf;
  CHECK_THAT(first_invalid_field(d, 3, signals), Contains("signal threshold = inf"));
}

SCENARIO("an excitation names a surface of the aircraft or none, with a finite value") {
  msg::Excitation e;
  e.surface(-1);
  CHECK(first_invalid_field(e, 5).empty());
  e.surface(4);
  e.value_rad(0.03);
  CHECK(first_invalid_field(e, 5).empty());
  e.surface(5);
  CHECK_THAT(first_invalid_field(e, 5), Contains("surface = 5"));
  e.surface(0);
  e.value_rad(kNaN);
  CHECK_THAT(first_invalid_field(e, 5), Contains("value_rad"));
}

SCENARIO("a problem ends the run naming the component, the step and the topic") {
  CHECK_NOTHROW(components::require_sound("autopilot", 12, "actuator_commands", ""));
  CHECK_THROWS_WITH(components::require_sound("autopilot", 12, "actuator_commands",
                                              "command_rad[1] = nan (not finite)"),
                    "autopilot: step 12: actuator_commands: command_rad[1] = nan (not finite)");
}

SCENARIO("a consumer never reads past a sample's fixed-size array, whatever its count says") {
  // Found by reading after the fuzzing of issue 24: the plant and the diagnosers looped to the
  // received count over a 12-entry array.
  msg::ActuatorCommands c;
  CHECK(checked_count(12, c.command_rad().size(), "actuator_commands") == 12);
  CHECK(checked_count(0, c.command_rad().size(), "actuator_commands") == 0);
  CHECK_THROWS_WITH(checked_count(13, c.command_rad().size(), "actuator_commands"),
                    "actuator_commands: count 13 beyond its array of 12");
  c.count(40);
  CHECK_THROWS_AS(fdisim::convert::plant_input_from_msg(c), std::invalid_argument);
}
