// SPDX-License-Identifier: MIT
#include "app/campaign/campaign_draw.h"

#include <cmath>

#include <yaml-cpp/yaml.h>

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

  double total = 0.0;
  for (const FaultClass& c : campaign.classes) total += c.weight;
  const FaultClass* chosen = &campaign.classes.back();
  double acc = 0.0;
  for (const FaultClass& c : campaign.classes) {
    acc += c.weight;
    if (u_class * total < acc) {
      chosen = &c;
      break;
    }
  }
  run.fault_class = chosen->name;

  YAML::Node node = YAML::Load(config::to_yaml(campaign.base));
  node["name"] = campaign.name + "-run-" + std::to_string(index);
  if (campaign.draw_seed) {
    node["seed"] = std::to_string(static_cast<std::uint64_t>(std::ldexp(u_seed, 53)));
  }
  if (chosen->kind == "none") {
    node["faults"] = YAML::Node(YAML::NodeType::Sequence);
  } else {
    const std::size_t n = chosen->targets.size();
    const std::string& target =
        chosen
            ->targets[std::min(n - 1, static_cast<std::size_t>(u_target * static_cast<double>(n)))];
    run.magnitude = chosen->magnitude ? round_to(draw(*chosen->magnitude, u_magnitude), 1e-4) : 0.0;
    const bool negative = chosen->random_sign && u_sign < 0.5;
    if (negative) run.magnitude = -run.magnitude;
    const double start_s = round_to(draw(chosen->start_s, u_start), 1e-3);
    const double duration_s = chosen->duration_s ? draw(*chosen->duration_s, u_duration) : 0.0;
    node["faults"] = YAML::Load(
        "[" + fault_yaml(*chosen, target, std::fabs(run.magnitude), negative, start_s, duration_s) +
        "]");
  }
  if (campaign.wind) {
    const WindDispersion& w = *campaign.wind;
    YAML::Node dryden(YAML::NodeType::Map);
    if (!w.intensities.empty()) {
      const std::size_t n = w.intensities.size();
      dryden["intensity"] =
          w.intensities[std::min(n - 1, static_cast<std::size_t>(u_wind * static_cast<double>(n)))];
    } else {
      dryden["wind_speed_20ft_mps"] =
          config::format_number(round_to(draw(*w.wind_speed_20ft_mps, u_wind), 1e-3));
    }
    node["wind"]["dryden"] = dryden;
  }
  if (campaign.model_uncertainty) {
    const std::string value =
        config::format_number(round_to(draw(*campaign.model_uncertainty, u_model), 1e-4));
    for (YAML::Node d : node["diagnosers"]) {
      if (d["params"]["model_uncertainty"].IsDefined()) d["params"]["model_uncertainty"] = value;
    }
  }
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
