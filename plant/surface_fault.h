// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <cstdint>

#include "fields/field.h"

namespace fdisim::plant {

/// What a faulty surface does. `none` only appears in the plant's ground truth.
enum class SurfaceFaultKind : std::uint8_t {
  none = 0,
  stuck,                  ///< lock-in-place at angle_rad (Rupp Eq. 2.2 with a given u_bar)
  lock_in_place,          ///< lock-in-place where it was when the fault began (Rupp Eq. 2.2)
  floating,               ///< free, no aerodynamic effect, trails toward 0 (SMAC-FDI sec. 4)
  hard_over,              ///< runs to a position limit at the rate limit, stays there
  loss_of_effectiveness,  ///< follows its command, aerodynamic effect times factor
  oscillating,            ///< time-varying stuck position u_bar(t) (Rupp sec. 4.3, Eq. 4.1)
};

/// The one name table of the kinds: scenario files, fault events, ground truth, errors, docs.
inline fields::EnumNames<SurfaceFaultKind> enum_names(SurfaceFaultKind) {
  using K = SurfaceFaultKind;
  static constexpr fields::EnumName<K> kNames[] = {
      {K::none, "none"},
      {K::stuck, "stuck"},
      {K::lock_in_place, "lock_in_place"},
      {K::floating, "floating"},
      {K::hard_over, "hard_over"},
      {K::loss_of_effectiveness, "loss_of_effectiveness"},
      {K::oscillating, "oscillating"}};
  return fields::names_of(kNames);
}

/// The scenario file's name of a kind ("none" for none).
inline const char* surface_fault_kind_name(SurfaceFaultKind kind) { return fields::name_of(kind); }

enum class HardOverLimit : std::uint8_t { max, min };
inline fields::EnumNames<HardOverLimit> enum_names(HardOverLimit) {
  static constexpr fields::EnumName<HardOverLimit> kNames[] = {{HardOverLimit::max, "max"},
                                                               {HardOverLimit::min, "min"}};
  return fields::names_of(kNames);
}

enum class Waveform : std::uint8_t { square, sine };
inline fields::EnumNames<Waveform> enum_names(Waveform) {
  static constexpr fields::EnumName<Waveform> kNames[] = {{Waveform::square, "square"},
                                                          {Waveform::sine, "sine"}};
  return fields::names_of(kNames);
}

/// One fault on one surface over the base steps [start_step, end_step); end_step = INT64_MAX
/// means it never ends. Times are integer steps (the scenario reader converts seconds once).
/// When a fault ends the surface follows its command again from where it is.
///
/// `{surface, angle_rad, start_step, end_step}` makes a stuck fault. Members a kind does not use
/// are ignored.
struct SurfaceFault {
  int surface = -1;        ///< index into model::AircraftParams::surfaces
  double angle_rad = 0.0;  ///< stuck: the locked angle [rad]
  std::int64_t start_step = 0;
  std::int64_t end_step = INT64_MAX;
  SurfaceFaultKind kind = SurfaceFaultKind::stuck;
  HardOverLimit to = HardOverLimit::max;  ///< hard_over: which limit
  double factor = 1.0;                    ///< loss_of_effectiveness: in [0, 1) [-]
  Waveform waveform = Waveform::square;   ///< oscillating
  double amplitude_rad = 0.0;             ///< oscillating: >= 0 [rad]
  std::int64_t period_ns = 0;             ///< oscillating: > 0 [ns]
  double offset_rad = 0.0;                ///< oscillating: centre of the wave [rad]

  bool active_at(std::int64_t k) const { return k >= start_step && k < end_step; }
};

}  // namespace fdisim::plant
