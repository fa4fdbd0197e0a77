// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fields/field.h"
#include "model/sensor_readings.h"

namespace fdisim::plant {

/// The measured channels, in the fixed order diagnosers isolate to (names below). Sensor index
/// i < kSensorChannelCount is the primary sensor of channel i; redundant sensors follow.

enum class SensorFaultKind : std::uint8_t {
  none = 0,
  bias,          ///< y = y_healthy + value (SFDI Table 3, bias step)
  drift,         ///< y = y_healthy + rate (t - t_start) (SFDI Table 3, drift ramp)
  stuck,         ///< y = the sensor's last output before the fault began
  hard_failure,  ///< y = sigma n, n ~ N(0, 1): zero-mean white noise only (Rupp sec. 3.4)
  signal,        ///< y = y_healthy + s(t) (add) or y = s(t) (replace, Rupp Eq. 4.4), see below
};

/// The one name table of the kinds: scenario files, ground truth, errors, docs.
inline fields::EnumNames<SensorFaultKind> enum_names(SensorFaultKind) {
  using K = SensorFaultKind;
  static constexpr fields::EnumName<K> kNames[] = {{K::none, "none"},
                                                   {K::bias, "bias"},
                                                   {K::drift, "drift"},
                                                   {K::stuck, "stuck"},
                                                   {K::hard_failure, "hard_failure"},
                                                   {K::signal, "signal"}};
  return fields::names_of(kNames);
}

/// The scenario file's name of a kind ("none" for none).
inline const char* sensor_fault_kind_name(SensorFaultKind kind) { return fields::name_of(kind); }

/// SI unit suffix of a channel's values, for column names ("mps", "rad", "radps", "mps2", "m").

enum class SignalMode : std::uint8_t {
  add,      ///< the signal is added to the healthy reading
  replace,  ///< the sensor outputs the signal alone (Rupp Eq. 4.4 with y_bar = s(t))
};
inline fields::EnumNames<SignalMode> enum_names(SignalMode) {
  static constexpr fields::EnumName<SignalMode> kNames[] = {{SignalMode::add, "add"},
                                                            {SignalMode::replace, "replace"}};
  return fields::names_of(kNames);
}

/// One fault on one sensor over the base steps [start_step, end_step) (end_step = INT64_MAX:
/// never ends). Magnitudes in SI units of the channel (rad, rad/s, m/s, m/s^2, m). Members a
/// kind does not use are ignored.
///
/// signal: s(t) = offset + amplitude sin(omega t + phase), t = k dt the run time at the step
/// (absolute, not since the start: Rupp's h_f(t) = 0.5 + 0.5 sin(2t) from 4.5 s is then
/// offset 0.5, amplitude 0.5, omega 2, mode replace).
struct SensorFault {
  int sensor = -1;  ///< sensor index: channel for a primary sensor, 13 + i for redundant sensor i
  SensorFaultKind kind = SensorFaultKind::bias;
  std::int64_t start_step = 0;
  std::int64_t end_step = INT64_MAX;
  double value = 0.0;        ///< bias [SI]
  double rate_per_s = 0.0;   ///< drift [SI/s]
  double sigma = 0.0;        ///< hard_failure: noise standard deviation, >= 0 [SI]
  double offset = 0.0;       ///< signal [SI]
  double amplitude = 0.0;    ///< signal [SI]
  double omega_radps = 0.0;  ///< signal angular frequency [rad/s]
  double phase_rad = 0.0;    ///< signal [rad]
  SignalMode mode = SignalMode::add;

  bool active_at(std::int64_t k) const { return k >= start_step && k < end_step; }
};

}  // namespace fdisim::plant
