// SPDX-License-Identifier: MIT
#include "app/campaign/campaign_file.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/campaign/campaign_criteria.h"
#include "app/campaign/campaign_draw.h"
#include "app/campaign/campaign_envelope.h"
#include "config/config_error.h"
#include "config/diagnoser_kinds.h"
#include "config/fault_fields.h"
#include "config/field_visitors.h"
#include "config/yaml_reader.h"
#include "plant/sensor_fault.h"

namespace fdisim::campaign {
namespace {

namespace fs = std::filesystem;
using config::MapReader;
using config::Value;

// "none" (still air), then the scenario's own names of the Dryden levels (config/scenario.h).
std::vector<std::string> turbulence_levels() {
  std::vector<std::string> names = {"none"};
  for (const std::string& n : fields::names_list<config::DrydenIntensity>()) names.push_back(n);
  return names;
}

bool is_sensor_name(const config::Scenario& s, const std::string& name) {
  for (std::string_view c : model::kSensorChannelNames) {
    if (c == name) return true;
  }
  for (const config::ExtraSensorSpec& e : s.sensors.extra) {
    if (e.name == name) return true;
  }
  return false;
}

bool is_surface_name(const config::Scenario& s, const std::string& name) {
  for (const model::SurfaceParams& p : s.aircraft.surfaces) {
    if (p.name == name) return true;
  }
  return false;
}

FaultClass read_class(const Value& item, const config::Scenario& base) {
  MapReader m = item.as_map();
  FaultClass c;
  c.line = item.line();
  c.name = m.value("class").as_name();
  const Value kind = m.value("kind");
  c.kind = kind.as<std::string>();
  if (c.kind != "none") {
    const Value targets = m.value("targets");
    for (const Value& t : targets.as_sequence()) {
      const std::string name = t.as_name();
      const bool surface = is_surface_name(base, name);
      const bool sensor = is_sensor_name(base, name);
      if (!surface && !sensor) {
        t.fail("'" + name + "' is neither a surface of the base's aircraft nor a sensor");
      }
      if (!c.targets.empty() && sensor != c.sensor) {
        t.fail("a class's targets are all surfaces or all sensors");
      }
      c.sensor = sensor;
      c.targets.push_back(name);
    }
    if (c.targets.empty()) targets.fail("expected at least one target");
    // The kinds the fault table lets a campaign draw (config/fault_fields.h).
    std::optional<config::DrawableKind> info;
    std::string offered;
    for (const config::DrawableKind& k : config::drawable_fault_kinds()) {
      if (k.sensor != c.sensor) continue;
      offered += (offered.empty() ? "" : ", ") + k.kind;
      if (c.kind == k.kind) info = k;
    }
    if (!info) {
      kind.fail("expected a " + std::string(c.sensor ? "sensor" : "surface") +
                " fault kind a campaign can draw (" + offered + ", or none), found '" + c.kind +
                "'");
    }
    c.magnitude_key = info->magnitude_key;
    c.sign_key = info->sign_key;
    c.sign_names = info->sign_names;
    if (const std::optional<Value> mag = m.find("magnitude")) {
      if (c.magnitude_key.empty()) mag->fail("kind '" + c.kind + "' takes no magnitude");
      c.magnitude = read_range(*mag);
    } else if (!c.magnitude_key.empty()) {
      m.fail("kind '" + c.kind + "' needs 'magnitude' (its " + c.magnitude_key + ")");
    }
    c.random_sign = m.optional<bool>("random_sign", false);
    c.start_s = read_range(m.value("start_s"), config::in_range(0.0, config::kMaxTime_s));
    if (const std::optional<Value> d = m.find("duration_s")) {
      c.duration_s = read_range(*d, config::Bounds{0.0, config::kMaxTime_s, true, false});
    }
    if (const std::optional<Value> p = m.find("persistent")) {
      c.persistent = p->as<bool>();
      if (c.persistent && c.duration_s) p->fail("a persistent failure has no duration_s");
    }
  }
  c.weight = m.optional<double>("weight", 1.0, config::positive());
  m.finish();
  return c;
}

// Every class at both ends of its ranges goes through the scenario reader now, so that a bad
// magnitude is reported at the class's line, not as a failed run later.
void check_class(const Value& item, const FaultClass& c, const Campaign& campaign) {
  if (c.kind == "none") return;
  const double room_s = fault_room_s(campaign);
  const double last_end = c.start_s.max + (c.duration_s ? c.duration_s->max : 0.0);
  if (last_end >= room_s) {
    if (campaign.envelope.faults_per_run) {
      item.fail(
          "with faults_per_run, start_s and duration_s count from the fault's window, "
          "the shortest run cut into " +
          std::to_string(campaign.envelope.faults_per_run->max) + " windows of " +
          config::format_number(room_s) + " s; start_s + duration_s reaches " +
          config::format_number(last_end) + " s");
    }
    item.fail("the fault must start (and end) within the " +
              std::string(campaign.envelope.duration_s ? "shortest" : "base's") + " " +
              config::format_number(room_s) + " s run; start_s + duration_s reaches " +
              config::format_number(last_end) + " s");
  }
  const double mags[2] = {c.magnitude ? c.magnitude->min : 0.0,
                          c.magnitude ? c.magnitude->max : 0.0};
  for (const std::string& target : c.targets) {
    for (double mag : mags) {
      for (bool negative : {false, c.random_sign}) {
        const std::string text = fault_yaml(c, target, mag, negative, c.start_s.max,
                                            c.duration_s ? c.duration_s->max : 0.0);
        try {
          YAML::Node node = YAML::Load(config::to_yaml(campaign.base));
          node["duration_s"] = config::format_number(shortest_run_s(campaign));
          node["faults"] = YAML::Load("[" + text + "]");
          YAML::Emitter out;
          out << node;
          (void)config::load_scenario_text(out.c_str(), campaign.base.source_path);
        } catch (const config::ConfigError& e) {
          item.fail("class '" + c.name + "' draws a fault the scenario reader refuses (" + text +
                    "): " + e.message());
        }
      }
    }
  }
}

// The held-out discipline, checked: a validation campaign's tuning campaigns are tuning
// campaigns, and their seed is not its own (else its runs would be theirs).
void check_held_out(const Value& root, const Campaign& c) {
  if (c.judgement.held_out_from.empty()) return;
  const Value at = Value(root.node()["held_out_from"], root.node()["held_out_from"].Mark(), c.path,
                         "held_out_from");
  for (const std::string& file : c.judgement.held_out_from) {
    const std::string path = (fs::path(c.path).parent_path() / file).lexically_normal().string();
    YAML::Node tuning;
    try {
      tuning = config::read_yaml_file(path);
    } catch (const config::ConfigError& e) {
      at.fail(std::string("tuning campaign: ") + e.what());
    }
    if (!tuning["purpose"].IsDefined() || tuning["purpose"].as<std::string>() != "tuning") {
      at.fail(file + " is not a tuning campaign (purpose: tuning)");
    }
    if (tuning["seed"].IsDefined() && tuning["seed"].as<std::string>() == std::to_string(c.seed)) {
      at.fail(file + " has this campaign's seed " + std::to_string(c.seed) +
              ": the validation runs would be its tuning runs; give another seed");
    }
  }
}

}  // namespace

std::string fnv1a_hex(const std::string& bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char b : bytes) {
    h ^= b;
    h *= 0x100000001b3ULL;
  }
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

Campaign load_campaign(const std::string& path) {
  const YAML::Node node = config::read_yaml_file(path);
  MapReader root = Value(node, node.Mark(), path, "").as_map();
  Campaign c;
  c.path = path;
  {
    std::ifstream in(path, std::ios::binary);
    std::stringstream bytes;
    bytes << in.rdbuf();
    c.file_text = bytes.str();
    c.file_hash = fnv1a_hex(c.file_text);
  }
  c.name = root.value("name").as_name();
  const Value base = root.value("base");
  c.base_path = (fs::path(path).parent_path() / base.as<std::string>()).lexically_normal().string();
  try {
    c.base = config::load_scenario(c.base_path);
  } catch (const config::ConfigError& e) {
    base.fail(std::string("base scenario: ") + e.what());
  }
  c.runs = root.required<int>("runs", config::in_range(1, 1'000'000));
  if (const std::optional<Value> twin = root.find("autopilot_twin")) {
    c.autopilot_twin = twin->as<bool>();
    if (c.autopilot_twin && !c.base.mrac.enabled) {
      twin->fail("the base has no components.mrac to compare the plain autopilot with");
    }
  }
  c.seed = root.required<std::uint64_t>("seed");

  if (const std::optional<Value> diagnosers = root.find("diagnosers")) {
    c.base.diagnosers.clear();
    config::detail::read_diagnosers(diagnosers->as_sequence(), c.base);
  }

  MapReader dispersions = root.map("dispersions");
  c.draw_seed = dispersions.optional<bool>("seed", true);
  if (std::optional<MapReader> wind = dispersions.optional_map("wind")) {
    WindDispersion w;
    if (const std::optional<Value> levels = wind->find("intensity")) {
      for (const Value& level : levels->as_sequence()) {
        w.intensities.push_back(level.as_choice(turbulence_levels()));
      }
      if (w.intensities.empty()) {
        levels->fail("expected at least one of " + config::detail::join_names(turbulence_levels()));
      }
    }
    if (const std::optional<Value> w20 = wind->find("wind_speed_20ft_mps")) {
      if (!w.intensities.empty()) w20->fail("give 'intensity' or 'wind_speed_20ft_mps', not both");
      w.wind_speed_20ft_mps = read_range(*w20, config::in_range(0.0, 100.0));
    }
    if (w.intensities.empty() && !w.wind_speed_20ft_mps) {
      wind->fail(
          "expected 'intensity: [none, light, moderate, severe]' or 'wind_speed_20ft_mps: [min, "
          "max]'");
    }
    if (const std::optional<Value> p = wind->find("gust_probability")) {
      w.gust_probability = p->as<double>(config::in_range(0.0, 1.0));
      if (c.base.wind.gusts.empty()) p->fail("the base has no wind.gusts to switch on and off");
    }
    wind->finish();
    c.wind = w;
  }
  if (const std::optional<Value> mu = dispersions.find("model_uncertainty")) {
    bool any = false;
    for (const config::DiagnoserSpec& d : c.base.diagnosers) {
      any = any || YAML::Load(d.params_yaml)["model_uncertainty"].IsDefined();
    }
    if (!any) mu->fail("no diagnoser of the base has a 'model_uncertainty' parameter to disperse");
    c.model_uncertainty = read_range(*mu, config::in_range(0.0, 1.0));
  }
  read_envelope(dispersions, c);
  const Value faults = dispersions.value("faults");
  const std::vector<Value> items = faults.as_sequence();
  if (items.empty()) faults.fail("expected at least one fault class");
  for (const Value& item : items) {
    FaultClass fc = read_class(item, c.base);
    for (const FaultClass& other : c.classes) {
      if (other.name == fc.name) item.fail("duplicate fault class '" + fc.name + "'");
    }
    check_class(item, fc, c);
    c.classes.push_back(std::move(fc));
  }
  dispersions.finish();
  std::vector<std::string> class_names;
  for (const FaultClass& fc : c.classes) class_names.push_back(fc.name);
  c.judgement = read_judgement(root, class_names);
  check_held_out(root.self(), c);
  root.finish();
  return c;
}

}  // namespace fdisim::campaign
