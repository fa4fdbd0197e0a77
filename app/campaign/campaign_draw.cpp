// SPDX-License-Identifier: MIT
#include "app/campaign/campaign_draw.h"

#include <algorithm>
#include <cmath>
#include <set>

#include <yaml-cpp/yaml.h>

#include "app/campaign/diagnoser_model_error.h"
#include "config/yaml_reader.h"
#include "numerics/random.h"

namespace fdisim::campaign {
namespace {

double draw(const Range& r, double u) { return r.min + u * (r.max - r.min); }

// Drawn values are rounded so that the scenario text stays readable: times to 1 ms, magnitudes
// to 4 decimals of their file unit (both far below what any scheme resolves).
double round_to(double x, double step) { return std::round(x / step) * step; }

}  // namespace

std::string fault_yaml(const FaultClass& c, const std::string& target, double magnitude,
                       bool negative, double start_s, double duration_s) {
  std::string text =
      std::string("{") + (c.sensor ? "sensor: " : "surface: ") + target + ", kind: " + c.kind;
  if (!c.magnitude_key.empty()) {
    text +=
        ", " + c.magnitude_key + ": " + config::format_number(negative ? -magnitude : magnitude);
  }
  if (!c.sign_key.empty()) text += ", " + c.sign_key + ": " + c.sign_names[negative ? 1 : 0];
  text += ", start_s: " + config::format_number(start_s);
  if (c.duration_s)
    text += ", end_s: " + config::format_number(round_to(start_s + duration_s, 1e-3));
  return text + "}";
}

namespace {

const FaultClass& choose_class(const Campaign& campaign, double u) {
  double total = 0.0;
  for (const FaultClass& c : campaign.classes) total += c.weight;
  double acc = 0.0;
  for (const FaultClass& c : campaign.classes) {
    acc += c.weight;
    if (u * total < acc) return c;
  }
  return campaign.classes.back();
}

const std::string& choose(const std::vector<std::string>& items, double u) {
  const std::size_t n = items.size();
  return items[std::min(n - 1, static_cast<std::size_t>(u * static_cast<double>(n)))];
}

// The uniforms of one fault, in their fixed order.
struct FaultUniforms {
  double target, magnitude, sign, start, duration;
};

// One fault of class c starting at origin_s + the class's start_s, as scenario YAML, with its
// signed magnitude. end_s: the end when the class gives no duration (0: none).
std::string draw_fault(const FaultClass& c, const std::vector<std::string>& targets,
                       const FaultUniforms& u, double origin_s, double end_s, double& magnitude) {
  const std::string& target = choose(targets, u.target);
  magnitude = c.magnitude ? round_to(draw(*c.magnitude, u.magnitude), 1e-4) : 0.0;
  const bool negative = c.random_sign && u.sign < 0.5;
  if (negative) magnitude = -magnitude;
  const double start_s = round_to(origin_s + draw(c.start_s, u.start), 1e-3);
  if (c.duration_s || end_s <= 0.0) {
    const double duration_s = c.duration_s ? draw(*c.duration_s, u.duration) : 0.0;
    return fault_yaml(c, target, std::fabs(magnitude), negative, start_s, duration_s);
  }
  FaultClass until_end = c;
  until_end.duration_s = Range{end_s - start_s, end_s - start_s};
  return fault_yaml(until_end, target, std::fabs(magnitude), negative, start_s, end_s - start_s);
}

// faults_per_run: n windows of equal length, one class drawn per window (fault-free windows
// stay empty); a fault without a duration lasts to its window's end (the last: to the run's),
// a persistent one to the run's end, and its target is not drawn again (a window whose class
// has no target left stays fault-free).
void draw_windows(const Campaign& campaign, numerics::RandomStream& stream, double run_s,
                  YAML::Node& node, DrawnRun& run) {
  const CountRange& count = *campaign.envelope.faults_per_run;
  const double u_count = stream.uniform();
  const int n = std::min(
      count.max,
      count.min + static_cast<int>(u_count * static_cast<double>(count.max - count.min + 1)));
  std::string faults;
  std::set<std::string> classes;
  std::set<std::string> failed;  // targets of persistent failures so far
  double window_start = 0.0;
  for (int k = 0; k < count.max; ++k) {
    // Always seven uniforms per possible window, so that window k's draws do not depend on n.
    const double u_class = stream.uniform();
    const double u_spread = stream.uniform();
    const FaultUniforms u{stream.uniform(), stream.uniform(), stream.uniform(), stream.uniform(),
                          stream.uniform()};
    if (k >= n) continue;
    const double window_end = round_to(run_s * (k + 1) / n, 1e-3);
    const FaultClass& c = choose_class(campaign, u_class);
    std::vector<std::string> targets;
    for (const std::string& t : c.targets) {
      if (!failed.count(t)) targets.push_back(t);
    }
    if (c.kind != "none" && targets.empty()) {
      window_start = window_end;
      continue;
    }
    classes.insert(c.name);
    if (c.kind != "none") {
      // The window's slack, what the class's latest start and longest fault leave of it
      // (without a duration: half of what its latest start leaves), moves the fault's start
      // by a uniform share, so that faults spread over long windows.
      const double room = window_end - window_start - c.start_s.max;
      const double slack =
          std::max(0.0, c.duration_s ? room - c.duration_s->max - 1e-3 : 0.5 * room);
      double magnitude = 0.0;
      const std::string text = draw_fault(c, targets, u, window_start + u_spread * slack,
                                          k + 1 < n && !c.persistent ? window_end : 0.0, magnitude);
      if (c.persistent) failed.insert(choose(targets, u.target));
      faults += (faults.empty() ? "" : ", ") + text;
      run.fault_classes.push_back(c.name);
      run.magnitudes.push_back(magnitude);
    }
    window_start = window_end;
  }
  node["faults"] = YAML::Load("[" + faults + "]");
  for (const std::string& c : classes) run.fault_class += (run.fault_class.empty() ? "" : "+") + c;
  run.magnitude = run.magnitudes.empty() ? 0.0 : run.magnitudes.front();
}

// The diagnosers' own models, each scaled by its own stream (docs/CAMPAIGNS.md).
void draw_model_error(const Campaign& campaign, const DrawnRun& run, YAML::Node& node) {
  const ModelErrorDispersion& e = *campaign.envelope.model_error;
  std::size_t i = 0;
  for (YAML::Node d : node["diagnosers"]) {
    const config::DiagnoserSpec& spec = campaign.base.diagnosers.at(i++);
    if (std::find(e.diagnosers.begin(), e.diagnosers.end(), spec.name) == e.diagnosers.end()) {
      continue;
    }
    numerics::RandomStream stream(numerics::derive_seed(run.draw_seed, "model-error/" + spec.name));
    const model::AircraftParams own = with_model_error(
        spec.has_aircraft ? spec.aircraft : campaign.base.aircraft, e.terms,
        [&] { return round_to(1.0 + e.relative * (2.0 * stream.uniform() - 1.0), 1e-6); });
    YAML::Emitter out;
    config::detail::write_aircraft(out, own);
    d["aircraft"] = YAML::Load(out.c_str());
  }
}

}  // namespace

DrawnRun draw_run(const Campaign& campaign, int index) {
  DrawnRun run;
  run.index = index;
  run.draw_seed = numerics::derive_seed(campaign.seed, "run-" + std::to_string(index));
  numerics::RandomStream stream(run.draw_seed);
  // Always nine draws in this order, used or not, so that each value depends on the run only.
  const double u_class = stream.uniform();
  const double u_target = stream.uniform();
  const double u_magnitude = stream.uniform();
  const double u_sign = stream.uniform();
  const double u_start = stream.uniform();
  const double u_duration = stream.uniform();
  const double u_wind = stream.uniform();
  const double u_model = stream.uniform();
  const double u_seed = stream.uniform();
  // The envelope's own stream, in a fixed order too: airspeed, altitude, run length, gust,
  // then faults_per_run's windows.
  numerics::RandomStream envelope(numerics::derive_seed(run.draw_seed, "envelope"));
  const double u_airspeed = envelope.uniform();
  const double u_altitude = envelope.uniform();
  const double u_length = envelope.uniform();
  const double u_gust = envelope.uniform();
  const EnvelopeDispersion& env = campaign.envelope;

  YAML::Node node = YAML::Load(config::to_yaml(campaign.base));
  node["name"] = campaign.name + "-run-" + std::to_string(index);
  if (campaign.draw_seed) {
    node["seed"] = std::to_string(static_cast<std::uint64_t>(std::ldexp(u_seed, 53)));
  }
  if (env.airspeed_mps) {
    node["initial"]["trim"]["airspeed_mps"] =
        config::format_number(round_to(draw(*env.airspeed_mps, u_airspeed), 1e-3));
  }
  if (env.altitude_m) {
    node["initial"]["trim"]["altitude_m"] =
        config::format_number(round_to(draw(*env.altitude_m, u_altitude), 1e-3));
  }
  double run_s = static_cast<double>(campaign.base.duration_ns) * 1e-9;
  if (env.duration_s) {
    // A whole number of base steps, as the scenario reader requires.
    const std::int64_t dt_ns = campaign.base.dt_ns;
    const std::int64_t steps = std::llround(draw(*env.duration_s, u_length) * 1e9 / dt_ns);
    node["duration_s"] = config::format_seconds(steps * dt_ns);
    run_s = static_cast<double>(steps * dt_ns) * 1e-9;
  }
  if (env.faults_per_run) {
    draw_windows(campaign, envelope, run_s, node, run);
  } else {
    const FaultClass& chosen = choose_class(campaign, u_class);
    run.fault_class = chosen.name;
    if (chosen.kind == "none") {
      node["faults"] = YAML::Node(YAML::NodeType::Sequence);
    } else {
      const std::string text =
          draw_fault(chosen, chosen.targets, {u_target, u_magnitude, u_sign, u_start, u_duration},
                     0.0, 0.0, run.magnitude);
      node["faults"] = YAML::Load("[" + text + "]");
      run.fault_classes.push_back(chosen.name);
      run.magnitudes.push_back(run.magnitude);
    }
  }
  if (campaign.wind) {
    const WindDispersion& w = *campaign.wind;
    YAML::Node dryden(YAML::NodeType::Map);
    if (!w.intensities.empty()) {
      const std::string& level = choose(w.intensities, u_wind);
      if (level == "none") {
        if (node["wind"].IsDefined()) node["wind"].remove("dryden");
      } else {
        dryden["intensity"] = level;
        node["wind"]["dryden"] = dryden;
      }
    } else {
      dryden["wind_speed_20ft_mps"] =
          config::format_number(round_to(draw(*w.wind_speed_20ft_mps, u_wind), 1e-3));
      node["wind"]["dryden"] = dryden;
    }
    if (w.gust_probability && u_gust >= *w.gust_probability) {
      node["wind"]["gusts"] = YAML::Node(YAML::NodeType::Sequence);
    }
  }
  if (campaign.model_uncertainty) {
    const std::string value =
        config::format_number(round_to(draw(*campaign.model_uncertainty, u_model), 1e-4));
    for (YAML::Node d : node["diagnosers"]) {
      if (d["params"]["model_uncertainty"].IsDefined()) d["params"]["model_uncertainty"] = value;
    }
  }
  if (env.model_error) draw_model_error(campaign, run, node);
  YAML::Emitter out;
  out << node;
  run.scenario = config::load_scenario_text(out.c_str(), campaign.base.source_path);
  // The same diagnosers as the base's, so their relative paths (sfdi weights:) are taken from
  // the files that wrote them, which need not be the base's own file (it may have a base:).
  for (std::size_t i = 0; i < run.scenario.diagnosers.size(); ++i) {
    run.scenario.diagnosers[i].source_file = campaign.base.diagnosers.at(i).source_file;
  }
  run.scenario_yaml = config::to_yaml(run.scenario);
  return run;
}

}  // namespace fdisim::campaign
