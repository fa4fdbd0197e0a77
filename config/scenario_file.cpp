// SPDX-License-Identifier: MIT
// The scenario file (deploy/scenarios/*.yaml); format reference: docs/SCENARIO.md.
#include <algorithm>
#include <cassert>
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "config/aircraft_entry.h"
#include "config/autopilot_gains_file.h"
#include "config/component_fields.h"
#include "config/diagnoser_kinds.h"
#include "config/field_visitors.h"
#include "config/plugins.h"
#include "config/scenario.h"
#include "config/scenario_base.h"
#include "config/yaml_reader.h"
#include "model/surface_vector.h"
#include "plant/fault_events.h"

namespace fdisim::config {

double test_input_rad(const TestInputSpec& input, std::int64_t t_ns) {
  if (t_ns < input.start_ns) return 0.0;
  // The elapsed time in integer ns first, so that every step's value is the same on any run.
  const double elapsed_s = static_cast<double>(t_ns - input.start_ns) * 1e-9;
  return input.amplitude_rad * std::sin(input.frequency_radps * elapsed_s);
}

std::int64_t Scenario::step_at_or_after(std::int64_t t_ns) const {
  assert(dt_ns > 0);
  // Integer division truncates toward zero, which is already the ceiling for t_ns < 0.
  const std::int64_t q = t_ns / dt_ns;
  return t_ns % dt_ns > 0 ? q + 1 : q;
}

namespace {

constexpr std::int64_t kNsPerS = 1'000'000'000;
constexpr std::int64_t kDefaultBaseRate_hz = 200;

const Bounds kTime = in_range(0.0, kMaxTime_s);

std::string join(const std::vector<std::string>& items) {
  std::string text;
  for (const std::string& item : items) text += (text.empty() ? "" : ", ") + item;
  return text;
}

// TrimRequest and AutopilotReference: their tables (plant/trim.h, control/autopilot.h).
template <class Point>
Point read_flight_point(MapReader map, Point point) {
  read_fields(map, point);
  map.finish();
  return point;
}

template <class Point>
void write_flight_point(YAML::Emitter& out, Point point) {
  out << YAML::Flow << YAML::BeginMap;
  FieldWriter writer(out);
  visit_fields(writer, point);
  out << YAML::EndMap;
}

// The whole table of a section as a map of its own (flow: on one line).
template <class Section>
void write_section(YAML::Emitter& out, const char* key, Section section, bool flow) {
  out << YAML::Key << key << YAML::Value;
  if (flow) out << YAML::Flow;
  out << YAML::BeginMap;
  FieldWriter writer(out);
  visit_fields(writer, section);
  out << YAML::EndMap;
}

// A relative path names a file relative to the file that wrote it (which, on a base:, need
// not be the scenario's own file).
std::string folder_of(const Value& v) {
  return std::filesystem::path(v.file()).parent_path().string();
}

// surfaces: redundant copies of the aircraft's surfaces (Rupp sec. 5.2), appended in order.
void read_surface_clones(const std::vector<Value>& items, Scenario& s) {
  for (const Value& item : items) {
    MapReader map = item.as_map();
    const Value name = map.value("name");
    const std::string clone_name = name.as_name();
    std::vector<std::string> names;
    for (const model::SurfaceParams& p : s.aircraft.surfaces) names.push_back(p.name);
    if (std::find(names.begin(), names.end(), clone_name) != names.end()) {
      name.fail("expected a new surface name, found '" + clone_name +
                "', which the aircraft already has (surfaces: " + join(names) + ")");
    }
    const Value source = map.value("clone_of");
    const std::string source_name = source.as<std::string>();
    const auto found = std::find(names.begin(), names.end(), source_name);
    if (found == names.end()) {
      source.fail("unknown surface '" + source_name + "' (surfaces of aircraft '" +
                  s.aircraft.name + "': " + join(names) + ")");
    }
    const double efficiency =
        map.optional<double>("efficiency", 1.0, Bounds{0.0, 100.0, true, false});
    map.finish();
    if (s.aircraft.surfaces.size() >= static_cast<std::size_t>(model::kMaxSurfaces)) {
      item.fail("expected at most " + std::to_string(model::kMaxSurfaces) +
                " surfaces in all, this clone is one more");
    }
    const SurfaceCloneSpec clone{clone_name, source_name, efficiency};
    s.aircraft = detail::with_surface_clones(std::move(s.aircraft), {clone});
    s.surface_clones.push_back(clone);
  }
}

void read_base_rate(MapReader& root, Scenario& s) {
  const std::optional<Value> v = root.find("base_rate_hz");
  const std::int64_t rate_hz = v ? v->as<std::int64_t>(in_range(1, 1e9)) : kDefaultBaseRate_hz;
  if (kNsPerS % rate_hz != 0) {
    v->fail(
        "expected a rate that divides 1e9 exactly (so that the base step is a whole "
        "number of ns), found " +
        std::to_string(rate_hz) + " (1e9 / " + std::to_string(rate_hz) + " = " +
        format_number(static_cast<double>(kNsPerS) / static_cast<double>(rate_hz)) + " ns)");
  }
  s.dt_ns = kNsPerS / rate_hz;
}

void read_duration(const Value& v, Scenario& s) {
  s.duration_ns = seconds_to_ns(v.as<double>(Bounds{0.0, kMaxTime_s, true, false}));
  const std::string step = "the base step (" + format_seconds(s.dt_ns) + " s)";
  if (s.duration_ns < s.dt_ns) v.fail("expected at least " + step + ", found " + v.node().Scalar());
  if (s.duration_ns % s.dt_ns != 0) {
    v.fail("expected a whole number of base steps of " + format_seconds(s.dt_ns) + " s, found " +
           v.node().Scalar() + " s (" +
           format_number(static_cast<double>(s.duration_ns) / static_cast<double>(s.dt_ns)) +
           " steps)");
  }
}

// Sensor channels: file units (faults' magnitudes, redundant sensors' sigma) and defaults.
struct ChannelInfo {
  const char* name;
  double scale;      ///< file value * scale = SI
  const char* unit;  ///< of the file value
  double model::SensorNoise::*sigma;
};
const ChannelInfo kChannels[] = {
    {"airspeed", 1.0, "m/s", &model::SensorNoise::airspeed_mps},
    {"alpha", kDegToRad, "deg", &model::SensorNoise::alpha_rad},
    {"beta", kDegToRad, "deg", &model::SensorNoise::beta_rad},
    {"p", kDegToRad, "deg/s", &model::SensorNoise::gyro_radps},
    {"q", kDegToRad, "deg/s", &model::SensorNoise::gyro_radps},
    {"r", kDegToRad, "deg/s", &model::SensorNoise::gyro_radps},
    {"ax", 1.0, "m/s^2", &model::SensorNoise::accel_mps2},
    {"ay", 1.0, "m/s^2", &model::SensorNoise::accel_mps2},
    {"az", 1.0, "m/s^2", &model::SensorNoise::accel_mps2},
    {"roll", kDegToRad, "deg", &model::SensorNoise::attitude_rad},
    {"pitch", kDegToRad, "deg", &model::SensorNoise::attitude_rad},
    {"yaw", kDegToRad, "deg", &model::SensorNoise::attitude_rad},
    {"altitude", 1.0, "m", &model::SensorNoise::altitude_m},
};
static_assert(sizeof(kChannels) / sizeof(kChannels[0]) == model::kSensorChannelCount);

std::vector<std::string> channel_names() {
  std::vector<std::string> names;
  for (const ChannelInfo& c : kChannels) names.emplace_back(c.name);
  return names;
}

const ChannelInfo& channel_info(const std::string& channel) {
  for (const ChannelInfo& c : kChannels) {
    if (channel == c.name) return c;
  }
  assert(false && "channel was checked against kChannels");
  return kChannels[0];
}

void read_extra_sensors(const std::vector<Value>& items, Scenario& s) {
  for (const Value& item : items) {
    MapReader map = item.as_map();
    ExtraSensorSpec e;
    const Value name = map.value("name");
    e.name = name.as_name();
    const std::vector<std::string> channels = channel_names();
    if (std::find(channels.begin(), channels.end(), e.name) != channels.end()) {
      name.fail("expected a name that is not a channel name (" + join(channels) + "), found '" +
                e.name + "'");
    }
    for (const ExtraSensorSpec& other : s.sensors.extra) {
      if (other.name == e.name) name.fail("duplicate sensor name '" + e.name + "'");
    }
    e.channel = map.value("channel").as_choice(channels);
    const ChannelInfo& c = channel_info(e.channel);
    e.sigma = s.sensors.sigma.*c.sigma;
    if (const std::optional<Value> sigma = map.find("sigma")) {
      e.sigma = from_file_units(sigma->as<double>(non_negative()), c.scale);
    }
    map.finish();
    if (s.sensors.extra.size() >= static_cast<std::size_t>(model::kMaxExtraSensors)) {
      item.fail("expected at most " + std::to_string(model::kMaxExtraSensors) +
                " redundant sensors, this is one more");
    }
    s.sensors.extra.push_back(e);
  }
}

// components.mrac (docs/SCENARIO.md, MRAC).
void read_mrac(std::optional<MapReader> mrac, Scenario& s) {
  s.mrac.enabled = mrac.has_value();
  if (!mrac) return;
  read_fields(*mrac, s.mrac);
  for (const char* key : {"P_m_roots", "Lambda_roots"}) {
    const std::optional<Value> roots = mrac->find(key);
    if (roots && roots->as_sequence().empty()) {
      roots->fail("expected a non-empty list of negative real roots");
    }
  }
  mrac->finish();
}

void read_components(MapReader components, Scenario& s) {
  MapReader plant = components.map("plant");
  read_fields(plant, s.plant);
  plant.finish();

  std::optional<MapReader> sensors = components.optional_map("sensors");
  s.sensors.enabled = sensors.has_value();
  if (sensors) {
    read_fields(*sensors, s.sensors);
    read_extra_sensors(sensors->sequence("extra"), s);
    sensors->finish();
  }

  // Without a reference the autopilot holds the trim point it starts from.
  s.autopilot.reference = {s.trim.airspeed_mps, s.trim.altitude_m, s.trim.heading_rad};
  s.autopilot.reference_given = false;
  std::optional<MapReader> autopilot = components.optional_map("autopilot");
  s.autopilot.enabled = autopilot.has_value();
  if (autopilot) {
    read_fields(*autopilot, s.autopilot);
    s.autopilot.reference_given = autopilot->find("reference").has_value();
    s.autopilot.gains_given = autopilot->find("gains").has_value();
    autopilot->finish();
  }

  read_mrac(components.optional_map("mrac"), s);

  std::optional<MapReader> recorder = components.optional_map("recorder");
  s.recorder.enabled = recorder.has_value();
  if (recorder) {
    read_fields(*recorder, s.recorder);
    recorder->finish();
  }
  components.finish("component");
}

std::string window_text(const FaultSpec& f) {
  return "[" + format_seconds(f.start_ns) + ", " +
         (f.end_ns == kNever ? std::string("end") : format_seconds(f.end_ns)) + ") s";
}

// The keys each fault kind takes besides surface, kind, start_s and end_s (docs/SCENARIO.md).
template <class Kind>
struct FaultKindKeys {
  Kind kind;
  std::vector<std::string> keys;
};
using SurfaceKind = plant::SurfaceFaultKind;
using SensorKind = plant::SensorFaultKind;
const FaultKindKeys<SurfaceKind> kFaultKinds[] = {
    {SurfaceKind::stuck, {"angle_deg"}},
    {SurfaceKind::lock_in_place, {}},
    {SurfaceKind::floating, {}},
    {SurfaceKind::hard_over, {"to"}},
    {SurfaceKind::loss_of_effectiveness, {"factor"}},
    {SurfaceKind::oscillating, {"waveform", "amplitude_deg", "period_s", "offset_deg"}},
};

// The keys of each sensor fault kind besides sensor, kind, start_s and end_s.
const FaultKindKeys<SensorKind> kSensorFaultKinds[] = {
    {SensorKind::bias, {"value"}},
    {SensorKind::drift, {"rate"}},
    {SensorKind::stuck, {}},
    {SensorKind::hard_failure, {"sigma"}},
    {SensorKind::signal, {"offset", "amplitude", "frequency_radps", "phase_deg", "mode"}},
};

// A value of an enum by its name table (plant/surface_fault.h, plant/sensor_fault.h); "none"
// names no fault and is not a choice.
template <class E>
E read_enum(const Value& v) {
  std::vector<std::string> names = fields::names_list<E>();
  names.erase(std::remove(names.begin(), names.end(), "none"), names.end());
  E value{};
  fields::parse_name(v.as_choice(names), value);
  return value;
}

template <class Kind, std::size_t N>
const FaultKindKeys<Kind>& kind_keys(const FaultKindKeys<Kind> (&table)[N], Kind kind) {
  for (const FaultKindKeys<Kind>& k : table) {
    if (kind == k.kind) return k;
  }
  assert(false && "every kind of the name table has its keys");
  return table[0];
}

// A key of another kind (angle_deg on a floating fault) is an unknown key; say whose it is,
// which finish() alone cannot.
template <class Kind, std::size_t N>
void refuse_other_kinds_keys(const Value& item, Kind kind, const FaultKindKeys<Kind> (&table)[N],
                             const char* target_key) {
  const FaultKindKeys<Kind>& own = kind_keys(table, kind);
  const std::string kind_name = fields::name_of(kind);
  for (auto it = item.node().begin(); it != item.node().end(); ++it) {
    if (!it->first.IsScalar()) continue;
    const std::string key = it->first.Scalar();
    if (std::find(own.keys.begin(), own.keys.end(), key) != own.keys.end()) continue;
    for (const FaultKindKeys<Kind>& other : table) {
      if (std::find(other.keys.begin(), other.keys.end(), key) == other.keys.end()) continue;
      std::vector<std::string> keys = {target_key, "kind"};
      keys.insert(keys.end(), own.keys.begin(), own.keys.end());
      keys.insert(keys.end(), {"start_s", "end_s"});
      const YAML::Mark mark = it->first.Mark();
      throw ConfigError(item.file(), mark.line + 1, mark.column + 1, item.path() + "." + key,
                        "unknown key '" + key + "' for a fault of kind '" + kind_name +
                            "' (it belongs to kind " + fields::name_of(other.kind) +
                            "; known keys of " + kind_name + ": " + join(keys) + ")");
    }
  }
}

std::string degrees_text(double rad) { return format_number(to_file_units(rad, kDegToRad)); }

std::string limits_text(const model::SurfaceParams& params) {
  return "[" + degrees_text(params.min_rad) + ", " + degrees_text(params.max_rad) + "] deg";
}

// The keys of f.kind, each checked; the caller reads the window.
void read_fault_kind_keys(MapReader& map, const Value& item, const model::SurfaceParams& params,
                          const Scenario& s, FaultSpec& f) {
  if (f.surface_kind == SurfaceKind::stuck) {
    const std::optional<Value> angle = map.find("angle_deg");
    if (!angle) {
      item.fail(
          "missing required key 'angle_deg' (a stuck fault needs its angle; kind "
          "lock_in_place locks the surface where it is)");
    }
    f.angle_rad = from_file_units(angle->as<double>(in_range(-90.0, 90.0)), kDegToRad);
    if (f.angle_rad < params.min_rad || f.angle_rad > params.max_rad) {
      angle->fail("expected an angle within the limits of '" + f.surface + "' " +
                  limits_text(params) + ", found " + angle->node().Scalar());
    }
  } else if (f.surface_kind == SurfaceKind::hard_over) {
    f.to = read_enum<plant::HardOverLimit>(map.value("to"));
  } else if (f.surface_kind == SurfaceKind::loss_of_effectiveness) {
    // factor 1 would be no fault; 0 is floating with the surface still following its command.
    f.factor = map.value("factor").as<double>(Bounds{0.0, 1.0, false, true});
  } else if (f.surface_kind == SurfaceKind::oscillating) {
    f.waveform = read_enum<plant::Waveform>(map.value("waveform"));
    const Value amplitude = map.value("amplitude_deg");
    f.amplitude_rad =
        from_file_units(amplitude.as<double>(Bounds{0.0, 90.0, true, false}), kDegToRad);
    const Value period = map.value("period_s");
    f.period_ns = seconds_to_ns(period.as<double>(Bounds{0.0, kMaxTime_s, true, false}));
    // Below two samples per period the wave aliases into something else.
    if (f.period_ns < 2 * s.dt_ns) {
      period.fail("expected a period of at least two base steps (" + format_seconds(2 * s.dt_ns) +
                  " s), found " + period.node().Scalar());
    }
    if (const std::optional<Value> offset = map.find("offset_deg")) {
      f.offset_rad = from_file_units(offset->as<double>(in_range(-90.0, 90.0)), kDegToRad);
    }
    if (f.offset_rad - f.amplitude_rad < params.min_rad ||
        f.offset_rad + f.amplitude_rad > params.max_rad) {
      amplitude.fail("expected offset_deg +- amplitude_deg within the limits of '" + f.surface +
                     "' " + limits_text(params) + ", found " + degrees_text(f.offset_rad) + " +- " +
                     amplitude.node().Scalar() + " deg");
    }
  }
}

// The keys of a sensor fault's kind, in the channel's file units.
void read_sensor_fault_kind_keys(MapReader& map, const Value& item, const ChannelInfo& c,
                                 FaultSpec& f) {
  const std::string units = std::string(" (channel '") + c.name + "', in " + c.unit;
  if (f.sensor_kind == SensorKind::bias) {
    f.value = from_file_units(map.value("value").as<double>(), c.scale);
  } else if (f.sensor_kind == SensorKind::drift) {
    f.rate_per_s = from_file_units(map.value("rate").as<double>(), c.scale);
  } else if (f.sensor_kind == SensorKind::hard_failure) {
    f.sigma = from_file_units(map.value("sigma").as<double>(non_negative()), c.scale);
  } else if (f.sensor_kind == SensorKind::signal) {
    const std::optional<Value> offset = map.find("offset");
    const std::optional<Value> amplitude = map.find("amplitude");
    if (!offset && !amplitude) {
      item.fail("a signal fault needs 'offset' or 'amplitude' (or both)" + units + ")");
    }
    if (offset) f.offset = from_file_units(offset->as<double>(), c.scale);
    if (amplitude) f.amplitude = from_file_units(amplitude->as<double>(non_negative()), c.scale);
    f.frequency_radps = map.optional<double>("frequency_radps", 0.0, non_negative());
    if (const std::optional<Value> phase = map.find("phase_deg")) {
      f.phase_rad = from_file_units(phase->as<double>(in_range(-360.0, 360.0)), kDegToRad);
    }
    if (const std::optional<Value> mode = map.find("mode"))
      f.mode = read_enum<plant::SignalMode>(*mode);
  }
}

void read_window(MapReader& map, const Scenario& s, FaultSpec& f) {
  const Value start = map.value("start_s");
  f.start_ns = seconds_to_ns(start.as<double>(kTime));
  if (f.start_ns > s.duration_ns) {
    start.fail("expected a start within the run (duration_s " + format_seconds(s.duration_ns) +
               "), found " + start.node().Scalar());
  }
  if (const std::optional<Value> end = map.find("end_s")) {
    f.end_ns = seconds_to_ns(end->as<double>(kTime));
    if (f.end_ns <= f.start_ns) {
      end->fail("expected end_s > start_s (" + format_seconds(f.start_ns) + "), found " +
                end->node().Scalar());
    }
  }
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

FaultSpec read_surface_fault(MapReader& map, const Value& item, const Value& surface,
                             const Scenario& s) {
  std::vector<std::string> surface_names;
  for (const model::SurfaceParams& p : s.aircraft.surfaces) surface_names.push_back(p.name);
  FaultSpec f;
  f.surface = surface.as<std::string>();
  const auto found = std::find(surface_names.begin(), surface_names.end(), f.surface);
  if (found == surface_names.end()) {
    surface.fail("unknown surface '" + f.surface + "' (surfaces of aircraft '" + s.aircraft.name +
                 "': " + join(surface_names) + ")");
  }
  const model::SurfaceParams& params = s.aircraft.surfaces[found - surface_names.begin()];
  if (const std::optional<Value> kind = map.find("kind"))
    f.surface_kind = read_enum<SurfaceKind>(*kind);
  read_fault_kind_keys(map, item, params, s, f);
  read_window(map, s, f);
  refuse_other_kinds_keys(item, f.surface_kind, kFaultKinds, "surface");
  return f;
}

FaultSpec read_sensor_fault(MapReader& map, const Value& item, const Value& sensor,
                            const Scenario& s) {
  FaultSpec f;
  f.sensor = sensor.as<std::string>();
  const std::vector<std::string> names = sensor_names(s);
  if (std::find(names.begin(), names.end(), f.sensor) == names.end()) {
    sensor.fail("unknown sensor '" + f.sensor + "' (channels: " + join(channel_names()) +
                (s.sensors.extra.empty()
                     ? std::string("; no redundant sensors")
                     : "; redundant sensors: " +
                           join({names.begin() + model::kSensorChannelCount, names.end()})) +
                ")");
  }
  if (!s.sensors.enabled)
    sensor.fail("a sensor fault needs the sensors component (components.sensors)");
  // No default kind: a sensor fault says what it is.
  f.sensor_kind = read_enum<SensorKind>(map.value("kind"));
  read_sensor_fault_kind_keys(map, item, channel_info(channel_of_sensor(s, f.sensor)), f);
  read_window(map, s, f);
  refuse_other_kinds_keys(item, f.sensor_kind, kSensorFaultKinds, "sensor");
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

void read_faults(const std::vector<Value>& items, Scenario& s) {
  for (std::size_t i = 0; i < items.size(); ++i) {
    MapReader map = items[i].as_map();
    // Asked only when present, so that an unknown-key error lists the keys of its target.
    const YAML::Node& node = items[i].node();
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
      items[i].fail("missing required key 'surface' or 'sensor' (what the fault acts on)");
    }
    const FaultSpec f = surface ? read_surface_fault(map, items[i], *surface, s)
                                : read_sensor_fault(map, items[i], *sensor, s);
    map.finish();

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

// The keys of a sensor fault, in the file units of its channel (the map is open).
void write_sensor_fault(YAML::Emitter& out, const Scenario& s, const FaultSpec& f) {
  const double scale = channel_info(channel_of_sensor(s, f.sensor)).scale;
  auto number = [&](const char* key, double si) {
    out << YAML::Key << key << YAML::Value << format_number(to_file_units(si, scale));
  };
  out << YAML::Key << "sensor" << YAML::Value << f.sensor;
  out << YAML::Key << "kind" << YAML::Value << fields::name_of(f.sensor_kind);
  if (f.sensor_kind == SensorKind::bias) {
    number("value", f.value);
  } else if (f.sensor_kind == SensorKind::drift) {
    number("rate", f.rate_per_s);
  } else if (f.sensor_kind == SensorKind::hard_failure) {
    number("sigma", f.sigma);
  } else if (f.sensor_kind == SensorKind::signal) {
    number("offset", f.offset);
    number("amplitude", f.amplitude);
    out << YAML::Key << "frequency_radps" << YAML::Value << format_number(f.frequency_radps);
    out << YAML::Key << "phase_deg" << YAML::Value << degrees_text(f.phase_rad);
    out << YAML::Key << "mode" << YAML::Value << fields::name_of(f.mode);
  }
  out << YAML::Key << "start_s" << YAML::Value << format_seconds(f.start_ns);
  if (f.end_ns != kNever) out << YAML::Key << "end_s" << YAML::Value << format_seconds(f.end_ns);
}

// Exactly three numbers, each within bounds.
Eigen::Vector3d read_vector3(const Value& v, const Bounds& bounds = Bounds{}) {
  const std::vector<Value> items = v.as_sequence();
  if (items.size() != 3) {
    v.fail("expected a list of 3 numbers, found " + std::to_string(items.size()) + " items");
  }
  return {items[0].as<double>(bounds), items[1].as<double>(bounds), items[2].as<double>(bounds)};
}

void write_vector3(YAML::Emitter& out, const Eigen::Vector3d& v) {
  out << YAML::Flow << YAML::BeginSeq;
  for (int i = 0; i < 3; ++i) out << format_number(v[i]);
  out << YAML::EndSeq;
}

// MIL-F-8785C 3.7.2.3: light, moderate, severe = W20 of 15, 30, 45 kt.
struct IntensityLevel {
  const char* name;
  double wind_speed_20ft_mps;
};
const IntensityLevel kIntensityLevels[] = {{"light", 7.7}, {"moderate", 15.4}, {"severe", 23.2}};

void read_dryden(MapReader map, WindConfig& w) {
  w.dryden = true;
  const std::optional<Value> level = map.find("intensity");
  const std::optional<Value> w20 = map.find("wind_speed_20ft_mps");
  const std::optional<Value> sigma = map.find("sigma_mps");
  const int given = (level ? 1 : 0) + (w20 ? 1 : 0) + (sigma ? 1 : 0);
  if (given != 1) {
    map.fail(
        "expected exactly one of 'intensity' (light, moderate, severe), "
        "'wind_speed_20ft_mps' (W20, MIL-F-8785C) or 'sigma_mps' (with 'scale_length_m'), "
        "found " +
        std::to_string(given));
  }
  if (level) {
    const std::string name = level->as_choice({"light", "moderate", "severe"});
    for (const IntensityLevel& l : kIntensityLevels) {
      if (name == l.name) w.wind_speed_20ft_mps = l.wind_speed_20ft_mps;
    }
  } else if (w20) {
    w.wind_speed_20ft_mps = w20->as<double>(in_range(0.0, 100.0));
  } else {
    w.explicit_intensity = true;
    w.sigma_mps = read_vector3(*sigma, in_range(0.0, 100.0));
    w.scale_length_m = read_vector3(map.value("scale_length_m"), Bounds{0.0, 1e6, true, false});
  }
  if (!sigma) {
    if (const std::optional<Value> lengths = map.find("scale_length_m")) {
      lengths->fail(
          "scale_length_m goes with sigma_mps only (the low-altitude model takes the "
          "scale lengths from the altitude)");
    }
  }
  map.finish();
}

void read_wind(MapReader map, Scenario& s) {
  WindConfig& w = s.wind;
  w.enabled = true;
  read_fields(map, w);
  if (std::optional<MapReader> dryden = map.optional_map("dryden")) read_dryden(*dryden, w);
  if (const std::optional<Value> gusts = map.find("gusts")) {
    const std::vector<Value> items = gusts->as_sequence();
    for (std::size_t i = 0; i < w.gusts.size(); ++i) {
      if (w.gusts[i].start_ns > s.duration_ns) {
        const Value start = items[i].as_map().value("start_s");
        start.fail("expected a start within the run (duration_s " + format_seconds(s.duration_ns) +
                   "), found " + start.node().Scalar());
      }
    }
  }
  map.finish();
}

void write_wind(YAML::Emitter& out, const WindConfig& w) {
  out << YAML::Key << "wind" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "constant_N_mps" << YAML::Value;
  write_vector3(out, w.constant_N_mps);
  if (w.dryden) {
    out << YAML::Key << "dryden" << YAML::Value << YAML::Flow << YAML::BeginMap;
    if (w.explicit_intensity) {
      out << YAML::Key << "sigma_mps" << YAML::Value;
      write_vector3(out, w.sigma_mps);
      out << YAML::Key << "scale_length_m" << YAML::Value;
      write_vector3(out, w.scale_length_m);
    } else {
      out << YAML::Key << "wind_speed_20ft_mps" << YAML::Value
          << format_number(w.wind_speed_20ft_mps);
    }
    out << YAML::EndMap;
  }
  WindConfig copy = w;
  FieldWriter(out).list({"gusts", "", ""}, copy.gusts);
  out << YAML::EndMap;
}

void read_test_inputs(const std::vector<Value>& items, Scenario& s) {
  for (const Value& item : items) {
    MapReader map = item.as_map();
    TestInputSpec in;
    const Value surface = map.value("surface");
    in.surface = surface.as<std::string>();
    std::vector<std::string> names;
    for (const model::SurfaceParams& p : s.aircraft.surfaces) names.push_back(p.name);
    const auto found = std::find(names.begin(), names.end(), in.surface);
    if (found == names.end()) {
      surface.fail("unknown surface '" + in.surface + "' (surfaces of aircraft '" +
                   s.aircraft.name + "': " + join(names) + ")");
    }
    in.surface_index = static_cast<int>(found - names.begin());
    in.amplitude_rad = map.required<double>("amplitude_deg", in_range(-90.0, 90.0)) * kDegToRad;
    in.frequency_radps = map.required<double>("frequency_radps", non_negative());
    in.start_ns = seconds_to_ns(map.optional<double>("start_s", 0.0, kTime));
    map.finish();
    s.test_inputs.push_back(in);
  }
}

void write_test_inputs(YAML::Emitter& out, const Scenario& s) {
  out << YAML::Key << "test_inputs" << YAML::Value << YAML::BeginSeq;
  for (const TestInputSpec& in : s.test_inputs) {
    out << YAML::BeginMap;
    out << YAML::Key << "surface" << YAML::Value << in.surface;
    out << YAML::Key << "amplitude_deg" << YAML::Value << degrees_text(in.amplitude_rad);
    out << YAML::Key << "frequency_radps" << YAML::Value << format_number(in.frequency_radps);
    out << YAML::Key << "start_s" << YAML::Value << format_seconds(in.start_ns);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
}

}  // namespace

namespace {
Scenario load_scenario_node(const YAML::Node& node, const std::string& path);
}  // namespace

Scenario load_scenario(const std::string& path) {
  return load_scenario_node(read_yaml_file(path), path);
}

Scenario load_scenario_text(const std::string& yaml, const std::string& source_path) {
  YAML::Node node;
  try {
    node = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw ConfigError(source_path, e.mark.line + 1, e.mark.column + 1, "",
                      "YAML syntax error: " + e.msg);
  }
  return load_scenario_node(node, source_path);
}

namespace {
Scenario load_scenario_node(const YAML::Node& node, const std::string& path) {
  MapReader root = scenario_root_on_bases(node, path).as_map();
  Scenario s;
  s.source_path = path;
  s.name = root.value("name").as_name();
  (void)root.find("base");  // already followed by scenario_root_on_bases
  // First, so that the kinds they register are known when the diagnosers are read.
  if (const std::optional<Value> plugins = root.find("plugins")) {
    load_plugins(plugins->as_sequence(), folder_of(*plugins), s.plugins);
  }
  s.aircraft = detail::read_aircraft_entry(root.value("aircraft"), s.aircraft_path);
  read_surface_clones(root.sequence("surfaces"), s);
  read_base_rate(root, s);
  read_duration(root.value("duration_s"), s);
  s.seed = root.required<std::uint64_t>("seed");

  if (std::optional<MapReader> initial = root.optional_map("initial")) {
    if (std::optional<MapReader> trim = initial->optional_map("trim")) {
      s.trim = read_flight_point(*trim, s.trim);
    }
    initial->finish();
  }
  read_components(root.map("components"), s);
  read_faults(root.sequence("faults"), s);
  if (std::optional<MapReader> wind = root.optional_map("wind")) read_wind(*wind, s);
  read_test_inputs(root.sequence("test_inputs"), s);
  detail::read_diagnosers(root.sequence("diagnosers"), s);
  detail::read_diagnoser_changes(root, s);
  root.finish();
  return s;
}
}  // namespace

std::string to_yaml(const Scenario& s) {
  assert(s.dt_ns > 0 && kNsPerS % s.dt_ns == 0);  // base_rate_hz must be exact
  YAML::Emitter out;
  // Content only, no paths: the same scenario gives the same text wherever it was loaded from.
  out << YAML::Comment("Resolved scenario (fdisim): every default filled in, aircraft inlined");
  out << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << YAML::DoubleQuoted << s.name;
  if (!s.plugins.empty()) {
    out << YAML::Key << "plugins" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (const std::string& p : s.plugins) out << YAML::DoubleQuoted << p;
    out << YAML::EndSeq;
  }
  out << YAML::Key << "aircraft" << YAML::Value;
  detail::write_aircraft(out, s.aircraft);
  out << YAML::Key << "duration_s" << YAML::Value << format_seconds(s.duration_ns);
  out << YAML::Key << "base_rate_hz" << YAML::Value << std::to_string(kNsPerS / s.dt_ns);
  out << YAML::Key << "seed" << YAML::Value << std::to_string(s.seed);
  out << YAML::Key << "initial" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "trim" << YAML::Value;
  write_flight_point(out, s.trim);
  out << YAML::EndMap;

  // A component left out is not enabled.
  out << YAML::Key << "components" << YAML::Value << YAML::BeginMap;
  write_section(out, "plant", s.plant, true);
  if (s.sensors.enabled) {
    out << YAML::Key << "sensors" << YAML::Value << YAML::BeginMap;
    SensorsConfig sensors = s.sensors;
    FieldWriter writer(out);
    visit_fields(writer, sensors);
    // Only when there are any, so that a scenario without them keeps its text (and run id).
    if (!s.sensors.extra.empty()) {
      out << YAML::Key << "extra" << YAML::Value << YAML::BeginSeq;
      for (const ExtraSensorSpec& e : s.sensors.extra) {
        out << YAML::Flow << YAML::BeginMap;
        out << YAML::Key << "name" << YAML::Value << e.name;
        out << YAML::Key << "channel" << YAML::Value << e.channel;
        out << YAML::Key << "sigma" << YAML::Value
            << format_number(to_file_units(e.sigma, channel_info(e.channel).scale));
        out << YAML::EndMap;
      }
      out << YAML::EndSeq;
    }
    out << YAML::EndMap;
  }
  if (s.autopilot.enabled) {
    out << YAML::Key << "autopilot" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "rate_divider" << YAML::Value << s.autopilot.rate_divider;
    // Left out when not given, so that it keeps following the trim point.
    if (s.autopilot.reference_given) {
      out << YAML::Key << "reference" << YAML::Value;
      write_flight_point(out, s.autopilot.reference);
    }
    // Only when on, so that other scenarios keep their text (and run id).
    if (s.autopilot.reconfigure) out << YAML::Key << "reconfigure" << YAML::Value << true;
    if (s.autopilot.gains_given) {
      out << YAML::Key << "gains" << YAML::Value;
      write_autopilot_gains(out, s.autopilot.gains);
    }
    out << YAML::EndMap;
  }
  if (s.mrac.enabled) write_section(out, "mrac", s.mrac, false);
  if (s.recorder.enabled) write_section(out, "recorder", s.recorder, true);
  out << YAML::EndMap;

  out << YAML::Key << "faults" << YAML::Value << YAML::BeginSeq;
  for (const FaultSpec& f : s.faults) {
    out << YAML::Flow << YAML::BeginMap;
    if (f.is_sensor_fault()) {
      write_sensor_fault(out, s, f);
      out << YAML::EndMap;
      continue;
    }
    out << YAML::Key << "surface" << YAML::Value << YAML::DoubleQuoted << f.surface;
    out << YAML::Key << "kind" << YAML::Value << fields::name_of(f.surface_kind);
    // Only the keys of the kind, as the reader wants them.
    if (f.surface_kind == SurfaceKind::stuck) {
      out << YAML::Key << "angle_deg" << YAML::Value << degrees_text(f.angle_rad);
    } else if (f.surface_kind == SurfaceKind::hard_over) {
      out << YAML::Key << "to" << YAML::Value << fields::name_of(f.to);
    } else if (f.surface_kind == SurfaceKind::loss_of_effectiveness) {
      out << YAML::Key << "factor" << YAML::Value << format_number(f.factor);
    } else if (f.surface_kind == SurfaceKind::oscillating) {
      out << YAML::Key << "waveform" << YAML::Value << fields::name_of(f.waveform);
      out << YAML::Key << "amplitude_deg" << YAML::Value << degrees_text(f.amplitude_rad);
      out << YAML::Key << "period_s" << YAML::Value << format_seconds(f.period_ns);
      out << YAML::Key << "offset_deg" << YAML::Value << degrees_text(f.offset_rad);
    }
    out << YAML::Key << "start_s" << YAML::Value << format_seconds(f.start_ns);
    if (f.end_ns != kNever) out << YAML::Key << "end_s" << YAML::Value << format_seconds(f.end_ns);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  // Only when given, so that a scenario without wind keeps its text (and run id).
  if (s.wind.enabled) write_wind(out, s.wind);
  // Left out when empty, so that scenarios without test inputs keep their text (and run id).
  if (!s.test_inputs.empty()) write_test_inputs(out, s);
  // Left out when empty, so that scenarios without diagnosers keep their text (and run id).
  if (!s.diagnosers.empty()) detail::write_diagnosers(out, s);
  detail::write_diagnoser_changes(out, s);
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace fdisim::config
