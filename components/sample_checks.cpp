// SPDX-License-Identifier: MIT
#include "components/sample_checks.h"

#include <cmath>
#include <stdexcept>

#include "numerics/field_check.h"

namespace fdisim::components {
namespace {

using numerics::field_problem;
using numerics::first_not_finite;

// "" when index is -1 or one of `count` targets.
std::string bad_index(const char* field, int index, int count, const char* of) {
  if (index >= -1 && index < count) return "";
  return field_problem(
      field, index,
      (std::string("not -1 nor one of the ") + std::to_string(count) + " " + of).c_str());
}

}  // namespace

std::string first_invalid_field(const msg::SensorReadings& r) {
  static const char* const kGyro[] = {"gyro_p_radps", "gyro_q_radps", "gyro_r_radps"};
  static const char* const kAccel[] = {"accel_x_mps2", "accel_y_mps2", "accel_z_mps2"};
  static const char* const kEuler[] = {"roll_rad", "pitch_rad", "yaw_rad"};
  static const char* const kAir[] = {"airspeed_mps", "alpha_rad", "beta_rad", "altitude_m"};
  const double air[] = {r.airspeed_mps(), r.alpha_rad(), r.beta_rad(), r.altitude_m()};
  for (std::string why :
       {first_not_finite(kGyro, r.gyro_B_radps()), first_not_finite(kAccel, r.accel_B_mps2()),
        first_not_finite(kEuler, r.euler_rad()), first_not_finite(kAir, air)}) {
    if (!why.empty()) return why;
  }
  return "";
}

std::string first_invalid_field(const msg::RedundantSensorReadings& r) {
  if (r.count() > r.value().size()) {
    return field_problem("count", r.count(), "more than a sample holds");
  }
  return first_not_finite("value", r.value(), r.count());
}

int checked_count(unsigned count, std::size_t capacity, const char* what) {
  if (count > capacity) {
    throw std::invalid_argument(std::string(what) + ": count " + std::to_string(count) +
                                " beyond its array of " + std::to_string(capacity));
  }
  return static_cast<int>(count);
}

std::string first_invalid_field(const msg::ActuatorCommands& c, const CommandLimits& limits,
                                const std::vector<int>& used) {
  const std::size_t n = limits.min_rad.size();
  if (c.count() != n) {
    return field_problem("count", c.count(),
                         ("not the aircraft's " + std::to_string(n) + " surfaces").c_str());
  }
  if (std::string why = first_not_finite("command_rad", c.command_rad(), c.count()); !why.empty()) {
    return why;
  }
  // Rounding of a clamp never leaves the travel; a micro-radian spares a limit read from text.
  constexpr double kSlack_rad = 1e-6;
  for (std::size_t i = 0; i < n; ++i) {
    bool commanded = used.empty();
    for (int u : used) commanded = commanded || u == static_cast<int>(i);
    const double v = c.command_rad()[i];
    if (commanded && (v < limits.min_rad[i] - kSlack_rad || v > limits.max_rad[i] + kSlack_rad)) {
      return field_problem("command_rad[" + std::to_string(i) + "]", v,
                           "beyond the surface's travel");
    }
  }
  const double t = c.throttle_cmd();
  if (!(t >= 0.0 && t <= 1.0)) return field_problem("throttle_cmd", t, "not within [0, 1]");
  return "";
}

std::string first_invalid_field(const msg::Diagnosis& d, int targets,
                                const std::vector<std::string>& signals) {
  for (std::string why : {bad_index("isolated_target", d.isolated_target(), targets, "targets"),
                          bad_index("under_test", d.under_test(), targets, "targets")}) {
    if (!why.empty()) return why;
  }
  if (d.signal_count() != signals.size()) {
    return field_problem(
        "signal_count", d.signal_count(),
        ("not the diagnoser's " + std::to_string(signals.size()) + " signals").c_str());
  }
  for (std::size_t i = 0; i < signals.size(); ++i) {
    const double v = d.signals()[i];
    if (std::isinf(v)) return field_problem("signal " + signals[i], v, "infinite");
  }
  return "";
}

std::string first_invalid_field(const msg::Excitation& e, int surfaces) {
  if (std::string why = bad_index("surface", e.surface(), surfaces, "surfaces"); !why.empty()) {
    return why;
  }
  if (!std::isfinite(e.value_rad())) return field_problem("value_rad", e.value_rad(), "not finite");
  return "";
}

void require_sound(const std::string& component, std::int64_t k, const std::string& topic,
                   const std::string& problem) {
  if (problem.empty()) return;
  throw std::runtime_error(component + ": step " + std::to_string(k) + ": " + topic + ": " +
                           problem);
}

}  // namespace fdisim::components
