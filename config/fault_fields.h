// SPDX-License-Identifier: MIT
#pragma once

// The table of a `faults:` entry (fields/field.h; docs/SCENARIO.md, Faults and Sensor faults):
// its target (`surface` or `sensor`), `kind`, the keys of that kind, and its window. The keys a
// kind takes follow `kind`, so the reader knows them once it has read the kind; a new kind adds
// its case below (the compiler points at each switch that lacks it) and nothing else here.
//
// What one entry cannot check alone (the surface's limits, the run's duration, faults that
// overlap) scenario_file.cpp checks after the read.

#include <string>
#include <type_traits>
#include <vector>

#include "config/field_visitors.h"
#include "config/scenario.h"
#include "config/sensor_channels.h"
#include "fields/field.h"

namespace fdisim::config {

/// The file unit of a sensor fault's magnitudes: its sensor's channel's.
struct FaultUnits {
  double magnitude_scale = 1.0;  ///< file value * scale = SI
  const char* magnitude_unit = kChannelUnit;
};

template <class V>
void visit_kind_fields(V& v, plant::SurfaceFaultKind kind, FaultSpec& f) {
  using fields::Field;
  using K = plant::SurfaceFaultKind;
  switch (kind) {
    case K::none:
    case K::lock_in_place:
    case K::floating:
      return;
    case K::stuck:
      v.field(Field{"angle_deg", "deg", "the angle it locks at, within the surface's limits",
                    fields::in_range(-90, 90)}
                  .scaled(kDegToRad)
                  .must_be_given(),
              f.surface_fault.angle_rad);
      return;
    case K::hard_over:
      v.field(Field{"to", "", "the position limit it runs to"}.must_be_given(), f.surface_fault.to);
      return;
    case K::loss_of_effectiveness:
      // 1 would be no fault; 0 is floating with the surface still following its command.
      v.field(Field{"factor", "", "its aerodynamic effect times factor",
                    fields::Range{0.0, 1.0, false, true}}
                  .must_be_given(),
              f.surface_fault.factor);
      return;
    case K::oscillating:
      v.field(Field{"waveform", "", "the wave of its position"}.must_be_given(),
              f.surface_fault.waveform);
      v.field(Field{"amplitude_deg", "deg", "the wave's amplitude",
                    fields::Range{0.0, 90.0, true, false}}
                  .scaled(kDegToRad)
                  .must_be_given(),
              f.surface_fault.amplitude_rad);
      v.field(Field{"period_s", "s", "the wave's period, at least two base steps",
                    fields::Range{0.0, kMaxTime_s, true, false}}
                  .in_nanoseconds()
                  .must_be_given(),
              f.surface_fault.period_ns);
      v.field(Field{"offset_deg", "deg", "the wave's centre; +- amplitude within the limits",
                    fields::in_range(-90, 90)}
                  .scaled(kDegToRad),
              f.surface_fault.offset_rad);
      return;
  }
}

template <class V>
void visit_kind_fields(V& v, plant::SensorFaultKind kind, FaultSpec& f, const FaultUnits& u) {
  using fields::Field;
  using K = plant::SensorFaultKind;
  const char* unit = u.magnitude_unit;
  switch (kind) {
    case K::none:
    case K::stuck:
      return;
    case K::bias:
      v.field(
          Field{"value", unit, "added to the reading"}.scaled(u.magnitude_scale).must_be_given(),
          f.sensor_fault.value);
      return;
    case K::drift:
      v.field(Field{"rate", "channel's unit/s", "the ramp added to the reading, per second"}
                  .scaled(u.magnitude_scale)
                  .must_be_given(),
              f.sensor_fault.rate_per_s);
      return;
    case K::hard_failure:
      v.field(Field{"sigma", unit, "the reading is this white noise only", fields::non_negative()}
                  .scaled(u.magnitude_scale)
                  .must_be_given(),
              f.sensor_fault.sigma);
      return;
    case K::signal:
      v.field(Field{"offset", unit, "s(t) = offset + amplitude sin(frequency t + phase)"}.scaled(
                  u.magnitude_scale),
              f.sensor_fault.offset);
      v.field(Field{"amplitude", unit, "of s(t); offset or amplitude (or both) given",
                    fields::non_negative()}
                  .scaled(u.magnitude_scale),
              f.sensor_fault.amplitude);
      v.field({"frequency_radps", "rad/s", "of s(t), t the run time", fields::non_negative()},
              f.sensor_fault.omega_radps);
      v.field(Field{"phase_deg", "deg", "of s(t)", fields::in_range(-360, 360)}.scaled(kDegToRad),
              f.sensor_fault.phase_rad);
      v.field({"mode", "", "add: y = y_healthy + s(t); replace: y = s(t)"}, f.sensor_fault.mode);
      return;
  }
}

/// The window: [start_s, end_s).
template <class V>
void visit_window_fields(V& v, FaultSpec& f) {
  using fields::Field;
  v.field(Field{"start_s", "s", "the fault's first instant, within the run",
                fields::in_range(0, kMaxTime_s)}
              .in_nanoseconds()
              .must_be_given(),
          f.start_ns);
  v.field(Field{"end_s", "s", "the fault's end, after start_s; absent: it does not end",
                fields::in_range(0, kMaxTime_s)}
              .never_when_absent(),
          f.end_ns);
}

/// A surface fault (f.surface set) or a sensor fault (f.sensor set): the keys of its target and
/// of f's kind. `units`: a sensor fault's magnitudes (its channel's).
template <class V>
void visit_fields(V& v, FaultSpec& f, const FaultUnits& units = {}) {
  using fields::Field;
  if (f.is_sensor_fault()) {
    v.field(Field{"sensor", "", "a channel or a redundant sensor (the error lists them)"}
                .a_name()
                .must_be_given(),
            f.sensor);
    v.field(Field{"kind", "", "the fault mode; the keys below it are its kinds' own"}
                .except("none")
                .must_be_given(),
            f.sensor_fault.kind);
    visit_kind_fields(v, f.sensor_fault.kind, f, units);
  } else {
    v.field(
        Field{"surface", "", "a surface of the aircraft (the error lists them)"}.must_be_given(),
        f.surface);
    v.field(
        Field{"kind", "", "the fault mode; the keys below it are its kinds' own"}.except("none"),
        f.surface_fault.kind);
    visit_kind_fields(v, f.surface_fault.kind, f);
  }
  visit_window_fields(v, f);
}

/// What a Monte Carlo campaign can draw of a fault kind (docs/CAMPAIGNS.md): a kind whose own
/// keys are none, or one required number (its magnitude), or one required choice of two names
/// (drawn by the sign: hard_over's `to`). Kinds with more keys (oscillating, signal) are not.
struct DrawableKind {
  std::string kind;
  bool sensor = false;
  std::string magnitude_key;  ///< "": the kind takes no magnitude
  std::string sign_key;       ///< "": none; else positive: sign_names[0], negative: [1]
  std::vector<std::string> sign_names;
};

namespace detail {
/// The shape of each key a table visits (number, choice of names, other; required or not).
class KeyShapes {
 public:
  struct Shape {
    std::string key;
    bool required = false;
    bool number = false;
    std::vector<std::string> names;  ///< an enum's (its excluded name left out)
  };
  template <class T>
  void field(const fields::Field& f, T&) {
    Shape shape{f.name, f.required, std::is_same_v<T, double>, {}};
    if constexpr (detail::is_named_enum<T>) shape.names = fields::names_list<T>(f.excluded);
    shapes.push_back(std::move(shape));
  }
  std::vector<Shape> shapes;
};
}  // namespace detail

/// The fault kinds a campaign can draw, surface kinds first, each in its name table's order.
inline std::vector<DrawableKind> drawable_fault_kinds() {
  std::vector<DrawableKind> kinds;
  auto consider = [&kinds](const std::string& name, bool sensor, const auto& visit) {
    detail::KeyShapes own;
    visit(own);
    DrawableKind k{name, sensor, "", "", {}};
    if (own.shapes.size() > 1) return;
    if (own.shapes.size() == 1) {
      const detail::KeyShapes::Shape& key = own.shapes.front();
      if (!key.required) return;
      if (key.number) {
        k.magnitude_key = key.key;
      } else if (key.names.size() == 2) {
        k.sign_key = key.key;
        k.sign_names = key.names;
      } else {
        return;
      }
    }
    kinds.push_back(std::move(k));
  };
  for (plant::SurfaceFaultKind kind : fields::values_list<plant::SurfaceFaultKind>("none")) {
    consider(fields::name_of(kind), false, [kind](detail::KeyShapes& v) {
      FaultSpec f;
      visit_kind_fields(v, kind, f);
    });
  }
  for (plant::SensorFaultKind kind : fields::values_list<plant::SensorFaultKind>("none")) {
    consider(fields::name_of(kind), true, [kind](detail::KeyShapes& v) {
      FaultSpec f;
      visit_kind_fields(v, kind, f, FaultUnits{});
    });
  }
  return kinds;
}

/// The keys of a fault of that kind, in table order.
template <class Kind>
std::vector<std::string> fault_keys(Kind kind) {
  FaultSpec f;
  if constexpr (std::is_same_v<Kind, plant::SensorFaultKind>) {
    f.sensor = "p";
    f.sensor_fault.kind = kind;
  } else {
    f.surface_fault.kind = kind;
  }
  std::vector<std::string> keys;
  KeyCollector collector(keys);
  visit_fields(collector, f);
  return keys;
}

}  // namespace fdisim::config
