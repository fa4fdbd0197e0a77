// SPDX-License-Identifier: MIT
#include "app/campaign/campaign_criteria.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "app/campaign/campaign_report.h"

namespace fdisim::campaign {
namespace {

using config::MapReader;
using config::Value;

constexpr double kInf = std::numeric_limits<double>::infinity();

const std::vector<std::string> kNumericAxes{"airspeed_mps", "altitude_m", "duration_s"};
const std::vector<std::string> kCategoryAxes{"turbulence", "faults"};
const std::vector<std::string> kTurbulenceLevels{"none", "light", "moderate", "severe"};
// The keys of a criteria entry that are criteria, in the order they are judged and printed.
// The delay percentiles (pNN_detection_s, ...) follow them in the file's order.
const std::vector<std::string> kFixedKeys{
    "max_false_alarms_per_hour", "min_detection_rate", "min_correct_isolation_rate",
    "max_misisolations",         "min_isolated_share", "max_alarm_share",
    "max_losses_of_control",     "max_peak_error_rad", "min_beats_autopilot_share"};
const std::vector<std::string> kDelayKinds{"detection", "isolation", "removal"};
// The criteria judged on the `tracking` rows (a controller's pitch tracking, issue 23), not on
// a diagnoser's verdicts; pNN_settled_error_rad is one too.
const std::vector<std::string> kTrackingKeys{"max_losses_of_control", "max_peak_error_rad",
                                             "min_beats_autopilot_share"};

bool contains(const std::vector<std::string>& v, const std::string& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

std::string fixed(double x, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, x);
  return text;
}

// pNN_<kind>_s -> (NN / 100, kind), pNN_settled_error_rad -> (NN / 100, "settled_error"), or
// nullopt when key is not a percentile criterion.
std::optional<std::pair<double, std::string>> delay_key(const std::string& key) {
  if (key.size() < 5 || key[0] != 'p') return std::nullopt;
  std::size_t i = 1;
  while (i < key.size() && std::isdigit(static_cast<unsigned char>(key[i]))) ++i;
  if (i == 1 || i > 4 || key.compare(i, 1, "_") != 0) return std::nullopt;
  const int nn = std::stoi(key.substr(1, i - 1));
  if (nn < 1 || nn > 100) return std::nullopt;
  for (const std::string& kind : kDelayKinds) {
    if (key.substr(i + 1) == kind + "_s") return std::make_pair(nn / 100.0, kind);
  }
  if (key.substr(i + 1) == "settled_error_rad") return std::make_pair(nn / 100.0, "settled_error");
  return std::nullopt;
}

bool is_tracking_criterion(const std::string& key) {
  const auto delay = delay_key(key);
  return contains(kTrackingKeys, key) || (delay && delay->second == "settled_error");
}

void read_cells(const Value& v, Judgement& j) {
  MapReader m = v.as_map();
  for (const Value& axis : m.value("by").as_sequence()) {
    const std::string name = axis.as<std::string>();
    if (!contains(kNumericAxes, name) && !contains(kCategoryAxes, name)) {
      axis.fail(
          "expected a cell axis: airspeed_mps, altitude_m, duration_s (with bin edges), "
          "turbulence or faults, found '" +
          name + "'");
    }
    for (const CellAxis& a : j.cells) {
      if (a.name == name) axis.fail("axis '" + name + "' given twice");
    }
    CellAxis a{name, {}};
    if (contains(kNumericAxes, name)) {
      const std::optional<Value> edges = m.find(name);
      if (!edges) axis.fail("numeric axis '" + name + "' needs its bin edges: " + name + ": [..]");
      for (const Value& e : edges->as_sequence()) a.edges.push_back(e.as<double>());
      if (a.edges.size() < 2) edges->fail("expected at least two bin edges");
      for (std::size_t i = 1; i < a.edges.size(); ++i) {
        if (a.edges[i] <= a.edges[i - 1]) edges->fail("expected ascending bin edges");
      }
    }
    j.cells.push_back(std::move(a));
  }
  m.finish("axis");
}

void read_criteria(const Value& v, const std::vector<std::string>& classes, Judgement& j) {
  for (const Value& item : v.as_sequence()) {
    MapReader m = item.as_map();
    Criterion base;
    base.line = item.line();
    base.fault_class = "all";
    if (const std::optional<Value> c = m.find("class")) {
      base.fault_class = c->as<std::string>();
      if (base.fault_class != "all" && !classes.empty() && !contains(classes, base.fault_class)) {
        c->fail("expected 'all' or a fault class of the campaign, found '" + base.fault_class +
                "'");
      }
    }
    for (const Value& d : m.sequence("diagnosers")) base.diagnosers.push_back(d.as_name());
    for (const Value& t : m.sequence("turbulence")) {
      const std::string level = t.as<std::string>();
      if (!contains(kTurbulenceLevels, level)) {
        t.fail("expected a turbulence level (none, light, moderate, severe), found '" + level +
               "'");
      }
      base.turbulence.push_back(level);
    }
    std::vector<Criterion> found;
    for (const std::string& key : kFixedKeys) {
      const std::optional<Value> limit = m.find(key);
      if (!limit) continue;
      Criterion c = base;
      c.key = key;
      const bool rate = key.find("_rate") != std::string::npos || key == "min_isolated_share" ||
                        key == "max_alarm_share" || key == "min_beats_autopilot_share";
      c.limit = limit->as<double>(rate ? config::in_range(0.0, 1.0) : config::non_negative());
      found.push_back(c);
    }
    for (const auto& entry : item.node()) {
      const std::string key = entry.first.as<std::string>();
      const auto delay = delay_key(key);
      if (!delay && key.size() > 1 && key[0] == 'p' &&
          std::isdigit(static_cast<unsigned char>(key[1]))) {
        m.value(key).fail(
            "expected a delay percentile pNN_detection_s, pNN_isolation_s or "
            "pNN_removal_s, or pNN_settled_error_rad (NN 1..100), found '" +
            key + "'");
      }
      if (!delay) continue;
      Criterion c = base;
      c.key = key;
      c.percentile = delay->first;
      c.limit = m.value(key).as<double>(config::non_negative());
      found.push_back(c);
    }
    m.finish("key");
    if (found.empty()) {
      item.fail(
          "expected at least one criterion: max_false_alarms_per_hour, min_detection_rate, "
          "min_correct_isolation_rate, max_misisolations, min_isolated_share, max_alarm_share, "
          "pNN_detection_s, pNN_isolation_s, pNN_removal_s (NN 1..100), or of the tracking: "
          "max_losses_of_control, max_peak_error_rad, min_beats_autopilot_share, "
          "pNN_settled_error_rad");
    }
    j.criteria.insert(j.criteria.end(), found.begin(), found.end());
  }
}

std::string bin_label(const CellAxis& a, double x) {
  const auto num = [](double e) { return config::format_number(e); };
  if (x < a.edges.front()) return "<" + num(a.edges.front());
  if (x > a.edges.back()) return ">" + num(a.edges.back());
  std::size_t i = 0;
  while (i + 2 < a.edges.size() && x >= a.edges[i + 1]) ++i;
  return num(a.edges[i]) + ".." + num(a.edges[i + 1]);
}

// Sort key of a run's cell: per axis, the bin's rank (numeric) or the category's rank.
std::vector<double> cell_rank(const std::vector<CellAxis>& axes, const RunPoint& p) {
  const std::vector<std::string>& kTurbulence = kTurbulenceLevels;
  std::vector<double> rank;
  for (const CellAxis& a : axes) {
    if (a.name == "turbulence") {
      const auto it = std::find(kTurbulence.begin(), kTurbulence.end(), p.turbulence);
      rank.push_back(it != kTurbulence.end() ? static_cast<double>(it - kTurbulence.begin()) : 9);
    } else if (a.name == "faults") {
      rank.push_back(p.faults);
    } else {
      const double x = a.name == "airspeed_mps" ? p.airspeed_mps
                       : a.name == "altitude_m" ? p.altitude_m
                                                : p.duration_s;
      rank.push_back(static_cast<double>(std::upper_bound(a.edges.begin(), a.edges.end() - 1, x) -
                                         a.edges.begin()));
    }
  }
  return rank;
}

struct Pick {
  int run = -1;
  double badness = -kInf;
  // Keeps the worst run; ties go to the lowest run index (the rows come in run order).
  void offer(int r, double b) {
    if (b > badness) {
      badness = b;
      run = r;
    }
  }
};

}  // namespace

std::string scope_label(const Criterion& c) {
  std::string label = c.fault_class;
  for (std::size_t i = 0; i < c.turbulence.size(); ++i) {
    label += (i == 0 ? " in " : "/") + c.turbulence[i];
  }
  return label;
}

namespace {

bool turbulence_selected(const Criterion& c, const std::string& level) {
  return c.turbulence.empty() || contains(c.turbulence, level);
}

bool diagnoser_selected(const Criterion& c, const std::string& d) {
  return c.diagnosers.empty() || contains(c.diagnosers, d);
}

bool class_selected(const Criterion& c, const std::string& fault_class) {
  return c.fault_class == "all" || c.fault_class == fault_class;
}

// The run's classes: with faults_per_run, runs.fault_class joins its windows' classes by '+'.
bool run_has_class(const std::string& run_classes, const std::string& c) {
  std::stringstream in(run_classes);
  std::string token;
  while (std::getline(in, token, '+')) {
    if (token == c) return true;
  }
  return false;
}

std::string scientific(double x) {
  char text[64];
  std::snprintf(text, sizeof text, "%.3g", x);
  return text;
}

// A tracking criterion on one controller's rows of a cell; `autopilot`: the twins' rows by run.
Verdict judge_tracking(const Criterion& c, const std::string& cell, const std::string& controller,
                       const std::map<int, const RunRow*>& runs_in_cell,
                       const std::vector<const TrackingRow*>& rows,
                       const std::map<int, const TrackingRow*>& autopilot) {
  Verdict v;
  v.cell = cell;
  v.diagnoser = controller;
  v.criterion = c;
  Pick worst;
  int hits = 0;
  double peak = 0.0;
  std::vector<double> values;
  for (const TrackingRow* r : rows) {
    if (!runs_in_cell.count(r->run)) continue;
    if (c.fault_class != "all" &&
        !run_has_class(runs_in_cell.at(r->run)->fault_class, c.fault_class)) {
      continue;
    }
    if (c.key == "max_losses_of_control") {
      ++v.n;
      if (r->lost) {
        ++hits;
        worst.offer(r->run, r->peak_rad);
      }
    } else if (c.key == "max_peak_error_rad") {
      ++v.n;
      peak = std::max(peak, r->peak_rad);
      worst.offer(r->run, r->peak_rad);
    } else if (c.key == "min_beats_autopilot_share") {
      const auto twin = autopilot.find(r->run);
      if (twin == autopilot.end()) continue;
      ++v.n;
      const TrackingRow& a = *twin->second;
      // Not worse on both, rms and peak, than the plain autopilot in the same run (equal only
      // where the failures disturbed nothing: a lock at trim in still air leaves both at 0).
      if (r->rms_rad <= a.rms_rad && r->peak_rad <= a.peak_rad) ++hits;
      // Its worst: the largest ratio to the twin (0 / 0, nothing disturbed: a tie, 1).
      const auto ratio_of = [](double mine, double twin) {
        return twin > 0.0 ? mine / twin : mine > 0.0 ? kInf : 1.0;
      };
      const double ratio =
          std::max(ratio_of(r->rms_rad, a.rms_rad), ratio_of(r->peak_rad, a.peak_rad));
      worst.offer(r->run, ratio);
    } else {
      if (!r->settled_rad) continue;  // a run without a failure has no settled error
      ++v.n;
      values.push_back(*r->settled_rad);
      worst.offer(r->run, *r->settled_rad);
    }
  }
  if (v.n > 0) {
    if (c.key == "max_losses_of_control") {
      v.figure = hits;
      v.figure_text = std::to_string(hits) + " of " + std::to_string(v.n) + " runs";
    } else if (c.key == "max_peak_error_rad") {
      v.figure = peak;
      v.figure_text = scientific(peak) + " rad (n " + std::to_string(v.n) + ")";
    } else if (c.key == "min_beats_autopilot_share") {
      v.figure = static_cast<double>(hits) / v.n;
      v.figure_text = fixed(100.0 * *v.figure, 0) + "% (" + std::to_string(hits) + "/" +
                      std::to_string(v.n) + ")";
    } else {
      std::sort(values.begin(), values.end());
      v.figure = *quantile(values, c.percentile);
      v.figure_text = scientific(*v.figure) + " rad (n " + std::to_string(v.n) + ")";
    }
    v.pass = c.key.rfind("min_", 0) == 0 ? *v.figure >= c.limit : *v.figure <= c.limit;
  }
  if (worst.run >= 0) {
    v.worst_run = worst.run;
    v.worst_seed = runs_in_cell.at(worst.run)->seed;
  }
  return v;
}

Verdict judge_one(const Criterion& c, const std::string& cell, const std::string& diagnoser,
                  const std::map<int, const RunRow*>& runs_in_cell,
                  const std::vector<const ResultRow*>& rows,
                  const std::vector<const FalseAlarmRow*>& alarms) {
  Verdict v;
  v.cell = cell;
  v.diagnoser = diagnoser;
  v.criterion = c;
  Pick worst;
  if (c.key == "max_false_alarms_per_hour" || c.key == "max_alarm_share") {
    const bool share = c.key == "max_alarm_share";
    int count = 0;
    double hours = 0.0;
    double alarm_hours = 0.0;
    for (const FalseAlarmRow* a : alarms) {
      if (c.fault_class != "all" &&
          !run_has_class(runs_in_cell.at(a->run)->fault_class, c.fault_class)) {
        continue;
      }
      ++v.n;
      count += a->count;
      hours += a->fault_free_s / 3600.0;
      alarm_hours += a->alarm_s / 3600.0;
      if (!share && a->count > 0) worst.offer(a->run, a->count);
      if (share && a->alarm_s > 0.0) worst.offer(a->run, a->alarm_s / a->fault_free_s);
    }
    if (hours > 0.0 && !share) {
      v.figure = count / hours;
      v.figure_text =
          fixed(*v.figure, 1) + " /h (" + std::to_string(count) + " in " + fixed(hours, 2) + " h)";
    } else if (hours > 0.0) {
      // The share of the fault-free flight spent in alarm: a raised alarm that stays is one
      // false alarm above, and all of its time here (issue 22: under 1 % in light turbulence).
      v.figure = alarm_hours / hours;
      v.figure_text = fixed(100.0 * *v.figure, 1) + "% (" + fixed(alarm_hours * 3600.0, 0) +
                      " s in " + fixed(hours, 2) + " h)";
    }
  } else {
    std::vector<double> values;
    int hits = 0;
    int at_start = 0;  // detections whose alarm was already up when the fault began
    double sum = 0.0;
    const std::optional<std::pair<double, std::string>> delay = delay_key(c.key);
    for (const ResultRow* r : rows) {
      if (!class_selected(c, r->fault_class)) continue;
      const bool misisolated = !r->isolated_as.empty() && r->isolated_as != r->target;
      if (c.key == "min_detection_rate") {
        ++v.n;
        hits += r->detected ? 1 : 0;
        at_start += r->alarm_at_start ? 1 : 0;
        worst.offer(r->run, r->detected ? r->detection_delay_s.value_or(0.0) : kInf);
      } else if (c.key == "min_correct_isolation_rate") {
        if (!r->can_isolate) continue;
        ++v.n;
        hits += r->isolation_correct ? 1 : 0;
        // A wrong target declared is worse than none; then the slowest right one.
        worst.offer(r->run, misisolated             ? 2e300
                            : !r->isolation_correct ? 1e300
                                                    : r->correct_isolation_delay_s.value_or(0.0));
      } else if (c.key == "max_misisolations") {
        ++v.n;
        if (misisolated) {
          ++hits;
          worst.offer(r->run, 1.0);
        }
      } else if (c.key == "min_isolated_share") {
        if (!r->can_isolate) continue;
        ++v.n;
        sum += r->correct_isolation_share;
        worst.offer(r->run, 1.0 - r->correct_isolation_share);
      } else if (delay) {
        std::optional<double> x;
        if (delay->second == "detection") {
          x = r->detection_delay_s;
        } else if (delay->second == "isolation") {
          if (!r->can_isolate) continue;
          x = r->correct_isolation_delay_s;
        } else {
          // Removal: of the faults that end and were detected (there was an alarm to clear).
          if (!r->end_s || !r->detected) continue;
          x = r->removal_delay_s;
        }
        ++v.n;
        values.push_back(x.value_or(kInf));
        worst.offer(r->run, x.value_or(kInf));
      }
    }
    if (v.n > 0) {
      if (c.key == "max_misisolations") {
        v.figure = hits;
        v.figure_text = std::to_string(hits) + " of " + std::to_string(v.n);
      } else if (c.key == "min_isolated_share") {
        v.figure = sum / v.n;
        v.figure_text = fixed(*v.figure, 3) + " (mean of " + std::to_string(v.n) + ")";
      } else if (delay) {
        std::sort(values.begin(), values.end());
        v.figure = *quantile(values, c.percentile);
        const auto missing = std::count(values.begin(), values.end(), kInf);
        v.figure_text = (std::isfinite(*v.figure) ? fixed(*v.figure, 2) + " s" : "never") + " (n " +
                        std::to_string(v.n) +
                        (missing ? ", " + std::to_string(missing) + " never" : "") + ")";
      } else {
        v.figure = static_cast<double>(hits) / v.n;
        v.figure_text = fixed(100.0 * *v.figure, 0) + "% (" + std::to_string(hits) + "/" +
                        std::to_string(v.n) +
                        (at_start ? ", " + std::to_string(at_start) + " at start" : "") + ")";
      }
    }
  }
  if (v.figure) {
    v.pass = c.key.rfind("min_", 0) == 0 ? *v.figure >= c.limit : *v.figure <= c.limit;
  }
  if (worst.run >= 0) {
    v.worst_run = worst.run;
    v.worst_seed = runs_in_cell.at(worst.run)->seed;
  }
  return v;
}

}  // namespace

Judgement read_judgement(MapReader& root, const std::vector<std::string>& classes) {
  Judgement j;
  if (const std::optional<Value> p = root.find("purpose")) {
    j.purpose = p->as_choice({"tuning", "validation"});
  }
  if (const std::optional<Value> held = root.find("held_out_from")) {
    if (j.purpose != "validation") held->fail("held_out_from goes with purpose: validation");
    for (const Value& f : held->as_sequence()) j.held_out_from.push_back(f.as<std::string>());
  }
  if (const std::optional<Value> cells = root.find("cells")) read_cells(*cells, j);
  if (const std::optional<Value> criteria = root.find("criteria")) {
    read_criteria(*criteria, classes, j);
  }
  return j;
}

Judgement judgement_of_text(const std::string& text, const std::string& source) {
  YAML::Node node;
  try {
    node = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw config::ConfigError(source, e.mark.line + 1, e.mark.column + 1, "", e.msg);
  }
  MapReader root = Value(node, node.Mark(), source, "").as_map();
  return read_judgement(root, {});
}

RunPoint run_point(const std::string& scenario_yaml) {
  const YAML::Node n = YAML::Load(scenario_yaml);
  RunPoint p;
  p.airspeed_mps = n["initial"]["trim"]["airspeed_mps"].as<double>();
  p.altitude_m = n["initial"]["trim"]["altitude_m"].as<double>();
  p.duration_s = n["duration_s"].as<double>();
  p.faults = static_cast<int>(n["faults"].size());
  const YAML::Node wind = n["wind"];
  const YAML::Node dryden = wind.IsDefined() ? wind["dryden"] : YAML::Node();
  if (!dryden.IsDefined() || dryden.IsNull()) {
    p.turbulence = "none";
  } else if (dryden["wind_speed_20ft_mps"].IsDefined()) {
    // The scenario reader's levels (MIL-F-8785C: 15, 30, 45 kt).
    const double w20 = dryden["wind_speed_20ft_mps"].as<double>();
    p.turbulence = w20 == 7.7    ? "light"
                   : w20 == 15.4 ? "moderate"
                   : w20 == 23.2 ? "severe"
                                 : "W20=" + config::format_number(w20);
  } else {
    p.turbulence = "sigma";
  }
  return p;
}

std::string cell_label(const std::vector<CellAxis>& axes, const RunPoint& p) {
  if (axes.empty()) return "all";
  std::string label;
  for (const CellAxis& a : axes) {
    std::string value;
    if (a.name == "turbulence") {
      value = p.turbulence;
    } else if (a.name == "faults") {
      value = std::to_string(p.faults);
    } else {
      value = bin_label(a, a.name == "airspeed_mps" ? p.airspeed_mps
                           : a.name == "altitude_m" ? p.altitude_m
                                                    : p.duration_s);
    }
    label += (label.empty() ? "" : ",") + a.name + "=" + value;
  }
  return label;
}

Judged judge(const Judgement& j, const std::vector<RunRow>& runs,
             const std::vector<ResultRow>& results, const std::vector<FalseAlarmRow>& alarms,
             const std::vector<TrackingRow>& tracking) {
  std::map<std::vector<double>, std::string> order;  // rank -> label
  std::map<int, std::string> cell_of;
  std::map<int, std::string> turbulence_of;
  std::map<std::string, std::map<int, const RunRow*>> runs_of;
  for (const RunRow& r : runs) {
    if (r.status != "ok") continue;
    const RunPoint p = run_point(r.scenario_yaml);
    turbulence_of[r.index] = p.turbulence;
    const std::string label = cell_label(j.cells, p);
    std::vector<double> rank = cell_rank(j.cells, p);
    order.emplace(rank, label);
    cell_of[r.index] = label;
    runs_of[label][r.index] = &r;
  }
  std::set<std::string> diagnosers;
  for (const FalseAlarmRow& a : alarms) diagnosers.insert(a.diagnoser);
  // The controllers of the tracking rows are judged on the tracking criteria only, the
  // diagnosers on the others; the autopilot twin is only the yardstick of the comparison.
  std::set<std::string> controllers;
  std::map<int, const TrackingRow*> autopilot;
  for (const TrackingRow& t : tracking) {
    if (!cell_of.count(t.run)) continue;
    controllers.insert(t.controller);
    if (t.controller == "autopilot") autopilot[t.run] = &t;
  }

  Judged out;
  std::set<std::string> seen;
  for (const auto& entry : order) {
    if (seen.insert(entry.second).second) out.cells.push_back(entry.second);
  }
  for (const std::string& cell : out.cells) {
    for (const std::string& d : diagnosers) {
      std::vector<const ResultRow*> rows;
      for (const ResultRow& r : results) {
        const auto it = cell_of.find(r.run);
        if (it != cell_of.end() && it->second == cell && r.diagnoser == d) rows.push_back(&r);
      }
      std::vector<const FalseAlarmRow*> fa;
      for (const FalseAlarmRow& a : alarms) {
        const auto it = cell_of.find(a.run);
        if (it != cell_of.end() && it->second == cell && a.diagnoser == d) fa.push_back(&a);
      }
      for (const Criterion& c : j.criteria) {
        if (!diagnoser_selected(c, d) || is_tracking_criterion(c.key)) continue;
        if (c.turbulence.empty()) {
          out.verdicts.push_back(judge_one(c, cell, d, runs_of[cell], rows, fa));
          continue;
        }
        // Only the cell's runs of the criterion's turbulence levels; none: not judged here.
        std::map<int, const RunRow*> in_level;
        for (const auto& [index, run] : runs_of[cell]) {
          if (turbulence_selected(c, turbulence_of[index])) in_level[index] = run;
        }
        if (in_level.empty()) continue;
        std::vector<const ResultRow*> level_rows;
        for (const ResultRow* r : rows) {
          if (in_level.count(r->run)) level_rows.push_back(r);
        }
        std::vector<const FalseAlarmRow*> level_fa;
        for (const FalseAlarmRow* a : fa) {
          if (in_level.count(a->run)) level_fa.push_back(a);
        }
        out.verdicts.push_back(judge_one(c, cell, d, in_level, level_rows, level_fa));
      }
    }
    for (const std::string& controller : controllers) {
      std::vector<const TrackingRow*> rows;
      for (const TrackingRow& t : tracking) {
        const auto it = cell_of.find(t.run);
        if (it != cell_of.end() && it->second == cell && t.controller == controller) {
          rows.push_back(&t);
        }
      }
      for (const Criterion& c : j.criteria) {
        if (!diagnoser_selected(c, controller) || !is_tracking_criterion(c.key)) continue;
        if (c.key == "min_beats_autopilot_share" && controller == "autopilot") continue;
        std::map<int, const RunRow*> in_level;
        for (const auto& [index, run] : runs_of[cell]) {
          if (turbulence_selected(c, turbulence_of[index])) in_level[index] = run;
        }
        if (in_level.empty()) continue;
        out.verdicts.push_back(judge_tracking(c, cell, controller, in_level, rows, autopilot));
      }
    }
  }
  return out;
}

}  // namespace fdisim::campaign
