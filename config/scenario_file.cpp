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
#include "config/faults_file.h"
#include "config/field_visitors.h"
#include "config/plugins.h"
#include "config/rate_checks.h"
#include "config/scenario.h"
#include "config/scenario_base.h"
#include "config/sensor_channels.h"
#include "config/yaml_reader.h"
#include "model/surface_vector.h"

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

// sensors.extra after its table's read: what one entry cannot check alone.
void check_extra_sensors(const std::vector<Value>& items, Scenario& s) {
  const std::vector<std::string> channels = channel_names();
  for (std::size_t i = 0; i < items.size(); ++i) {
    ExtraSensorSpec& e = s.sensors.extra[i];
    if (std::find(channels.begin(), channels.end(), e.name) != channels.end()) {
      items[i].as_map().value("name").fail("expected a name that is not a channel name (" +
                                           join(channels) + "), found '" + e.name + "'");
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (s.sensors.extra[j].name == e.name)
        items[i].as_map().value("name").fail("duplicate sensor name '" + e.name + "'");
    }
    if (i >= static_cast<std::size_t>(model::kMaxExtraSensors)) {
      items[i].fail("expected at most " + std::to_string(model::kMaxExtraSensors) +
                    " redundant sensors, this is one more");
    }
    // Its default depends on the channel (and on sensors.sigma): the table cannot hold it.
    if (!items[i].node()["sigma"]) e.sigma = s.sensors.sigma.*find_channel(e.channel)->sigma;
  }
}

const std::vector<MracPreset>& mrac_presets() {
  static const std::vector<MracPreset> presets = [] {
    const MracConfig robust;  // the struct's defaults are the robust preset
    MracConfig thesis;
    thesis.projection = false;
    thesis.dead_zone_rad = 0.0;
    thesis.sigma = 0.0;
    return std::vector<MracPreset>{
        {"robust",
         "the default (issue 23): theta projected onto the box derived from the group's "
         "efficiencies (docs/schemes/mrac.md, The robust law)",
         robust},
        {"thesis", "Rupp's law of chapter 2 as printed: no projection, dead zone or leakage",
         thesis},
    };
  }();
  return presets;
}

// components.mrac (docs/SCENARIO.md, MRAC).
void read_mrac(std::optional<MapReader> mrac, Scenario& s) {
  s.mrac.enabled = mrac.has_value();
  if (!mrac) return;
  // A preset sets the robust keys (the first is the default); keys given override it. The
  // resolved scenario writes the values, not the preset's name.
  if (const std::optional<Value> preset = mrac->find("preset")) {
    std::vector<std::string> names;
    for (const MracPreset& p : mrac_presets()) names.emplace_back(p.name);
    const std::string name = preset->as_choice(names);
    for (const MracPreset& p : mrac_presets()) {
      if (name == p.name) {
        s.mrac.projection = p.values.projection;
        s.mrac.projection_margin = p.values.projection_margin;
        s.mrac.dead_zone_rad = p.values.dead_zone_rad;
        s.mrac.sigma = p.values.sigma;
      }
    }
  }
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
    check_extra_sensors(sensors->sequence("extra"), s);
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

// wind.dryden after its table's read: exactly one form, and an intensity becomes its W20.
void check_dryden(MapReader& wind, DrydenSpec& d) {
  MapReader map = *wind.optional_map("dryden");
  const int given = (d.intensity ? 1 : 0) + (d.wind_speed_20ft_mps ? 1 : 0) + (d.sigma_mps ? 1 : 0);
  if (given != 1) {
    map.fail(
        "expected exactly one of 'intensity' (light, moderate, severe), "
        "'wind_speed_20ft_mps' (W20, MIL-F-8785C) or 'sigma_mps' (with 'scale_length_m'), "
        "found " +
        std::to_string(given));
  }
  if (d.sigma_mps && !d.scale_length_m) (void)map.value("scale_length_m");  // missing: says so
  if (!d.sigma_mps && d.scale_length_m) {
    map.value("scale_length_m")
        .fail(
            "scale_length_m goes with sigma_mps only (the low-altitude model takes the "
            "scale lengths from the altitude)");
  }
  // The resolved form names the W20 only, so that both spellings give one text (and run id).
  if (d.intensity) d.wind_speed_20ft_mps = wind_speed_20ft_mps(*d.intensity);
  d.intensity.reset();
}

void read_wind(MapReader map, Scenario& s) {
  WindConfig& w = s.wind;
  w.enabled = true;
  read_fields(map, w);
  if (w.dryden) check_dryden(map, *w.dryden);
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

// test_inputs after the table's read: each names a surface of the aircraft.
void check_test_inputs(const std::vector<Value>& items, Scenario& s) {
  std::vector<std::string> names;
  for (const model::SurfaceParams& p : s.aircraft.surfaces) names.push_back(p.name);
  for (std::size_t i = 0; i < items.size(); ++i) {
    TestInputSpec& in = s.test_inputs[i];
    const auto found = std::find(names.begin(), names.end(), in.surface);
    if (found == names.end()) {
      items[i].as_map().value("surface").fail("unknown surface '" + in.surface +
                                              "' (surfaces of aircraft '" + s.aircraft.name +
                                              "': " + join(names) + ")");
    }
    in.surface_index = static_cast<int>(found - names.begin());
  }
}

void read_test_inputs(MapReader& root, Scenario& s) {
  FieldReader reader(root);
  reader.list({"test_inputs", "", ""}, s.test_inputs);
  check_test_inputs(root.sequence("test_inputs"), s);
}

// A block map per input (not the list's one-line maps): the text of the resolved scenarios
// that have them.
void write_test_inputs(YAML::Emitter& out, const Scenario& s) {
  out << YAML::Key << "test_inputs" << YAML::Value << YAML::BeginSeq;
  for (TestInputSpec in : s.test_inputs) {
    out << YAML::BeginMap;
    FieldWriter writer(out);
    visit_fields(writer, in);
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
  detail::check_rates(root, s);
  detail::read_faults(root.sequence("faults"), s);
  if (std::optional<MapReader> wind = root.optional_map("wind")) read_wind(*wind, s);
  read_test_inputs(root, s);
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

  detail::write_faults(out, s);
  // Only when given, so that a scenario without wind keeps its text (and run id).
  if (s.wind.enabled) write_section(out, "wind", s.wind, false);
  // Left out when empty, so that scenarios without test inputs keep their text (and run id).
  if (!s.test_inputs.empty()) write_test_inputs(out, s);
  // Left out when empty, so that scenarios without diagnosers keep their text (and run id).
  if (!s.diagnosers.empty()) detail::write_diagnosers(out, s);
  detail::write_diagnoser_changes(out, s);
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace fdisim::config
