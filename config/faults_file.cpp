// SPDX-License-Identifier: MIT
// The scenario's `faults:` (docs/SCENARIO.md, Faults and Sensor faults): each entry is read and
// written through its table (fault_fields.h); what needs the rest of the scenario is checked
// after the read, at the key it is about.
#include "config/faults_file.h"

#include <algorithm>
#include <optional>
#include <string>
#include <utility>

#include "config/fault_fields.h"
#include "config/sensor_channels.h"
#include "plant/fault_events.h"

namespace fdisim::config::detail {
namespace {

using SurfaceKind = plant::SurfaceFaultKind;
using SensorKind = plant::SensorFaultKind;

std::string join(const std::vector<std::string>& items) {
  std::string text;
  for (const std::string& item : items) text += (text.empty() ? "" : ", ") + item;
  return text;
}

bool contains(const std::vector<std::string>& items, const std::string& item) {
  return std::find(items.begin(), items.end(), item) != items.end();
}

std::string window_text(const FaultSpec& f) {
  return "[" + format_seconds(f.start_ns) + ", " +
         (f.end_ns == kNever ? std::string("end") : format_seconds(f.end_ns)) + ") s";
}

std::string degrees_text(double rad) { return format_number(to_file_units(rad, kDegToRad)); }

std::string limits_text(const model::SurfaceParams& params) {
  return "[" + degrees_text(params.min_rad) + ", " + degrees_text(params.max_rad) + "] deg";
}

std::vector<std::string> sensor_names(const Scenario& s) {
  std::vector<std::string> names = channel_names();
  for (const ExtraSensorSpec& e : s.sensors.extra) names.push_back(e.name);
  return names;
}

const std::string& channel_of_sensor(const Scenario& s, const std::string& sensor) {
  for (const ExtraSensorSpec& e : s.sensors.extra) {
    if (e.name == sensor) return e.channel;
  }
  return sensor;
}

FaultUnits units_of(const Scenario& s, const std::string& sensor) {
  const ChannelInfo* c = find_channel(channel_of_sensor(s, sensor));
  return c ? FaultUnits{c->scale, c->unit} : FaultUnits{};
}

// A key of another kind (angle_deg on a floating fault) is an unknown key; say whose it is,
// which finish() alone cannot.
template <class Kind>
void refuse_other_kinds_keys(const Value& item, Kind kind) {
  const std::vector<std::string> own = fault_keys(kind);
  const std::string kind_name = fields::name_of(kind);
  for (auto it = item.node().begin(); it != item.node().end(); ++it) {
    if (!it->first.IsScalar()) continue;
    const std::string key = it->first.Scalar();
    if (contains(own, key)) continue;
    for (Kind other : fields::values_list<Kind>("none")) {
      if (!contains(fault_keys(other), key)) continue;
      const YAML::Mark mark = it->first.Mark();
      throw ConfigError(item.file(), mark.line + 1, mark.column + 1, item.path() + "." + key,
                        "unknown key '" + key + "' for a fault of kind '" + kind_name +
                            "' (it belongs to kind " + fields::name_of(other) + "; known keys of " +
                            kind_name + ": " + join(own) + ")");
    }
  }
}

// What a surface fault's keys must be on this aircraft and at this base step.
void check_surface_fault(MapReader& map, const Value& surface, const Scenario& s,
                         const FaultSpec& f) {
  std::vector<std::string> names;
  for (const model::SurfaceParams& p : s.aircraft.surfaces) names.push_back(p.name);
  const auto found = std::find(names.begin(), names.end(), f.surface);
  if (found == names.end()) {
    surface.fail("unknown surface '" + f.surface + "' (surfaces of aircraft '" + s.aircraft.name +
                 "': " + join(names) + ")");
  }
  const model::SurfaceParams& params = s.aircraft.surfaces[found - names.begin()];
  if (f.surface_fault.kind == SurfaceKind::stuck) {
    if (f.surface_fault.angle_rad < params.min_rad || f.surface_fault.angle_rad > params.max_rad) {
      const Value angle = map.value("angle_deg");
      angle.fail("expected an angle within the limits of '" + f.surface + "' " +
                 limits_text(params) + ", found " + angle.node().Scalar());
    }
  } else if (f.surface_fault.kind == SurfaceKind::oscillating) {
    // Below two samples per period the wave aliases into something else.
    if (f.surface_fault.period_ns < 2 * s.dt_ns) {
      const Value period = map.value("period_s");
      period.fail("expected a period of at least two base steps (" + format_seconds(2 * s.dt_ns) +
                  " s), found " + period.node().Scalar());
    }
    if (f.surface_fault.offset_rad - f.surface_fault.amplitude_rad < params.min_rad ||
        f.surface_fault.offset_rad + f.surface_fault.amplitude_rad > params.max_rad) {
      const Value amplitude = map.value("amplitude_deg");
      amplitude.fail("expected offset_deg +- amplitude_deg within the limits of '" + f.surface +
                     "' " + limits_text(params) + ", found " +
                     degrees_text(f.surface_fault.offset_rad) + " +- " + amplitude.node().Scalar() +
                     " deg");
    }
  }
}

void check_window(MapReader& map, const Scenario& s, const FaultSpec& f) {
  if (f.start_ns > s.duration_ns) {
    const Value start = map.value("start_s");
    start.fail("expected a start within the run (duration_s " + format_seconds(s.duration_ns) +
               "), found " + start.node().Scalar());
  }
  if (f.end_ns != kNever && f.end_ns <= f.start_ns) {
    const Value end = map.value("end_s");
    end.fail("expected end_s > start_s (" + format_seconds(f.start_ns) + "), found " +
             end.node().Scalar());
  }
}

// The sensor a fault names, checked before its table is read: its channel gives the file unit
// of the kind's magnitudes.
FaultUnits check_sensor(const Value& sensor, const Scenario& s) {
  const std::string name = sensor.as<std::string>();
  const std::vector<std::string> names = sensor_names(s);
  if (!contains(names, name)) {
    sensor.fail("unknown sensor '" + name + "' (channels: " + join(channel_names()) +
                (s.sensors.extra.empty()
                     ? std::string("; no redundant sensors")
                     : "; redundant sensors: " +
                           join({names.begin() + model::kSensorChannelCount, names.end()})) +
                ")");
  }
  if (!s.sensors.enabled)
    sensor.fail("a sensor fault needs the sensors component (components.sensors)");
  return units_of(s, name);
}

FaultSpec read_fault(const Value& item, const Scenario& s) {
  MapReader map = item.as_map();
  // Asked only when present, so that an unknown-key error lists the keys of its target.
  const YAML::Node& node = item.node();
  const bool is_map = node.IsMap();
  const bool has_sensor = is_map && static_cast<bool>(node["sensor"]);
  const bool has_surface = is_map && static_cast<bool>(node["surface"]);
  const std::optional<Value> surface =
      has_surface || !has_sensor ? map.find("surface") : std::nullopt;
  const std::optional<Value> sensor = has_sensor ? map.find("sensor") : std::nullopt;
  if (surface && sensor) {
    sensor->fail("a fault acts on a surface or on a sensor, not both (surface '" +
                 surface->node().Scalar() + "', sensor '" + sensor->node().Scalar() + "')");
  }
  if (!surface && !sensor) {
    item.fail("missing required key 'surface' or 'sensor' (what the fault acts on)");
  }

  FaultSpec f;
  FaultUnits units;
  if (sensor) {
    units = check_sensor(*sensor, s);
    f.sensor = sensor->as<std::string>();  // a sensor fault's table, then
  }
  FieldReader reader(map);
  visit_fields(reader, f, units);
  if (sensor) {
    refuse_other_kinds_keys(item, f.sensor_fault.kind);
  } else {
    refuse_other_kinds_keys(item, f.surface_fault.kind);
  }
  map.finish();

  if (surface) check_surface_fault(map, *surface, s, f);
  if (f.is_sensor_fault() && f.sensor_fault.kind == SensorKind::signal && !node["offset"] &&
      !node["amplitude"]) {
    const ChannelInfo* c = find_channel(channel_of_sensor(s, f.sensor));
    item.fail("a signal fault needs 'offset' or 'amplitude' (or both) (channel '" +
              std::string(c->name) + "', in " + c->unit + ")");
  }
  check_window(map, s, f);
  return f;
}

// At most plant::kMaxFaultEventsPerStep faults may begin or end at one base step.
void check_events_per_step(const std::vector<Value>& items, const Scenario& s) {
  std::vector<std::int64_t> steps;
  for (const FaultSpec& f : s.faults) {
    steps.push_back(s.step_at_or_after(f.start_ns));
    if (f.end_ns != kNever) steps.push_back(s.step_at_or_after(f.end_ns));
  }
  for (std::size_t i = 0; i < s.faults.size(); ++i) {
    const std::int64_t k = s.step_at_or_after(s.faults[i].start_ns);
    const auto n = std::count(steps.begin(), steps.end(), k);
    if (n > plant::kMaxFaultEventsPerStep) {
      items[i].fail("more than " + std::to_string(plant::kMaxFaultEventsPerStep) +
                    " faults begin or end at step " + std::to_string(k) + " (" + std::to_string(n) +
                    "); spread them over more steps");
    }
  }
}

// The common rows (target, kind, window) and, between kind and window, each kind's own, its doc
// led by the kinds that take it.
template <class Kind>
std::vector<FieldDoc> describe_kinds(FaultSpec& f, Kind& kind) {  // kind: a member of f
  std::vector<FieldDoc> as_given;  // its kind row has the default kind
  FieldDescriber given_describer(as_given);
  visit_fields(given_describer, f);
  std::vector<FieldDoc> rows;
  FieldDescriber common_describer(rows);
  kind = Kind::none;
  visit_fields(common_describer, f);
  rows[1] = as_given[1];
  std::vector<FieldDoc> own;
  std::vector<std::vector<std::string>> kinds_of;
  for (Kind k : fields::values_list<Kind>("none")) {
    kind = k;
    std::vector<FieldDoc> kind_rows;
    FieldDescriber describer(kind_rows);
    visit_fields(describer, f);
    for (const FieldDoc& row : kind_rows) {
      const auto is_key = [&](const FieldDoc& r) { return r.key == row.key; };
      if (std::any_of(rows.begin(), rows.end(), is_key)) continue;
      const auto found = std::find_if(own.begin(), own.end(), is_key);
      if (found == own.end()) {
        own.push_back(row);
        kinds_of.push_back({fields::name_of(k)});
      } else {
        kinds_of[static_cast<std::size_t>(found - own.begin())].push_back(fields::name_of(k));
      }
    }
  }
  for (std::size_t i = 0; i < own.size(); ++i) own[i].doc = join(kinds_of[i]) + ": " + own[i].doc;
  rows.insert(rows.begin() + 2, own.begin(), own.end());  // after the target and kind
  return rows;
}

}  // namespace

void read_faults(const std::vector<Value>& items, Scenario& s) {
  for (std::size_t i = 0; i < items.size(); ++i) {
    const FaultSpec f = read_fault(items[i], s);
    // Two faults on one target at once would contradict each other (two stuck angles).
    const std::string& target = f.is_sensor_fault() ? f.sensor : f.surface;
    for (std::size_t j = 0; j < s.faults.size(); ++j) {
      const FaultSpec& other = s.faults[j];
      const bool same = other.is_sensor_fault() == f.is_sensor_fault() &&
                        (f.is_sensor_fault() ? other.sensor : other.surface) == target;
      if (same && f.start_ns < other.end_ns && other.start_ns < f.end_ns) {
        items[i].fail("this fault on " + std::string(f.is_sensor_fault() ? "sensor " : "") + "'" +
                      target + "' over " + window_text(f) + " overlaps faults[" +
                      std::to_string(j) + "] (line " + std::to_string(items[j].line()) + ") over " +
                      window_text(other) + "; faults on one " +
                      (f.is_sensor_fault() ? "sensor" : "surface") + " must not overlap");
      }
    }
    s.faults.push_back(f);
  }
  check_events_per_step(items, s);
}

void write_faults(YAML::Emitter& out, const Scenario& s) {
  out << YAML::Key << "faults" << YAML::Value << YAML::BeginSeq;
  for (FaultSpec f : s.faults) {
    const FaultUnits units = f.is_sensor_fault() ? units_of(s, f.sensor) : FaultUnits{};
    out << YAML::Flow << YAML::BeginMap;
    FieldWriter writer(out);
    visit_fields(writer, f, units);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
}

std::vector<FieldDoc> describe_faults(bool sensor) {
  FaultSpec f;
  if (!sensor) return describe_kinds(f, f.surface_fault.kind);
  f.sensor = "p";
  return describe_kinds(f, f.sensor_fault.kind);
}

}  // namespace fdisim::config::detail
