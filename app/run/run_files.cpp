// SPDX-License-Identifier: MIT
#include "app/run/run_files.h"

#include "config/diagnoser_kinds.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "app/version.h"
#include "runtime/run_fingerprint.h"

namespace fdisim::run {
namespace {

using nlohmann::ordered_json;

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw std::runtime_error(path + ": write failed: " + std::strerror(errno));
}

// Division, not * 1e-9: 860000000 ns gives 0.86, not 0.8600000000000001.
double seconds(std::int64_t ns) { return static_cast<double>(ns) / 1e9; }
double deg(double rad) { return rad * 180.0 / M_PI; }

ordered_json optional_seconds(const std::optional<std::int64_t>& ns) {
  return ns ? ordered_json(seconds(*ns)) : ordered_json(nullptr);
}

// Per diagnoser: its false alarms and, per fault, the delays (README, "Scoring").
ordered_json diagnosis_summary(const RunResult& r) {
  ordered_json all = ordered_json::object();
  for (const RunResult::DiagnoserScores& d : r.diagnosers) {
    const record::FdiScorer& scorer = d.scorer;
    ordered_json j;
    j["kind"] = d.kind;
    j["false_alarms"] = scorer.false_alarm_times_ns().size();
    ordered_json times = ordered_json::array();
    for (std::int64_t t : scorer.false_alarm_times_ns()) times.push_back(seconds(t));
    j["false_alarm_times_s"] = times;
    if (!(d.present.size() == 1 && d.present[0].first == 0 &&
          d.present[0].second == std::numeric_limits<std::int64_t>::max())) {
      // Scored only over the time it was present (docs/ARCHITECTURE.md, Membership changes).
      ordered_json present = ordered_json::array();
      for (const auto& [from, to] : d.present) {
        const bool open = to == std::numeric_limits<std::int64_t>::max() || to > r.steps;
        present.push_back(
            {seconds(from * r.dt_ns), open ? seconds(r.steps * r.dt_ns) : seconds(to * r.dt_ns)});
      }
      j["present_s"] = present;
      j["scored"] =
          "only while present (present_s); a fault that starts while it is absent is "
          "scored from its next presence";
    }
    ordered_json faults = ordered_json::array();
    for (std::size_t i = 0; i < scorer.faults().size(); ++i) {
      const record::ScoredFault& f = scorer.faults()[i];
      const record::FaultScore& score = scorer.scores()[i];
      ordered_json fj;
      fj["fault"] = f.index;
      fj["target"] = f.target;
      fj["kind"] = f.kind;
      fj["start_s"] = seconds(f.start_ns);
      fj["end_s"] =
          f.end_ns == config::kNever ? ordered_json(nullptr) : ordered_json(seconds(f.end_ns));
      fj["detection_delay_s"] = optional_seconds(score.detection_delay_ns);
      fj["isolation_delay_s"] = optional_seconds(score.isolation_delay_ns);
      fj["isolated_as"] =
          score.isolated_as.empty() ? ordered_json(nullptr) : ordered_json(score.isolated_as);
      fj["isolation_correct"] = score.isolated_as == f.target;
      fj["removal_delay_s"] = optional_seconds(score.removal_delay_ns);
      fj["correct_isolation_delay_s"] = optional_seconds(score.correct_isolation_delay_ns);
      fj["correct_isolation_share"] = score.correct_isolation_share();
      fj["longest_ambiguity_s"] = seconds(score.longest_ambiguity_ns);
      faults.push_back(fj);
    }
    j["faults"] = faults;
    all[d.name] = j;
  }
  return all;
}

}  // namespace

void write_resolved_scenario(const std::string& dir, const config::Scenario& s) {
  write_text(dir + "/scenario.yaml", config::to_yaml(s));
  if (!s.diagnosers.empty()) {
    write_text(dir + "/diagnoser_params.yaml", config::resolved_diagnoser_params(s));
  }
}

void write_manifest(const std::string& dir, const config::Scenario& s, const RunResult& r) {
  ordered_json m;
  m["fdisim_version"] = kVersion;
  m["git_commit"] = kGitCommit;
  m["compiler"] = kCompiler;
  m["build_type"] = kBuildType;
  m["scenario"] = s.name;
  m["scenario_file"] = s.source_path;
  m["aircraft_file"] = s.aircraft_path;
  m["mode"] = "in-process";
  m["seed"] = s.seed;
  m["run_id"] = runtime::to_hex(r.run_id);
  m["dt_ns"] = s.dt_ns;
  m["steps"] = r.steps;
  ordered_json components = ordered_json::array();
  for (const std::string& name : r.schedule) components.push_back(name);
  m["schedule"] = components;
  m["membership_changes"] = ordered_json::parse(membership_changes_json(s, r.diagnoser_changes));
  m["fingerprint"] = runtime::to_hex(r.fingerprint);
  write_text(dir + "/manifest.json", m.dump(2) + "\n");
}

std::string summary_json(const config::Scenario& s, const RunResult& r) {
  ordered_json j;
  j["scenario"] = s.name;
  j["verdict"] = "ok";  // a run that ends early writes write_ended_early_summary instead
  j["steps"] = r.steps;
  j["sim_time_s"] = seconds(r.steps * r.dt_ns);
  j["wall_time_s"] = r.wall_time_s;
  j["real_time_factor"] = r.wall_time_s > 0 ? seconds(r.steps * r.dt_ns) / r.wall_time_s : 0.0;
  j["fingerprint"] = runtime::to_hex(r.fingerprint);
  ordered_json trim;
  trim["alpha_deg"] = deg(r.trim.alpha_rad);
  trim["throttle"] = r.trim.throttle;
  ordered_json deflections = ordered_json::object();
  for (std::size_t i = 0; i < s.aircraft.surfaces.size(); ++i) {
    deflections[s.aircraft.surfaces[i].name] =
        deg(r.trim.deflection_rad[static_cast<Eigen::Index>(i)]);
  }
  trim["deflection_deg"] = deflections;
  j["trim"] = trim;
  if (r.has_metrics) {
    const record::FlightMetrics& f = r.metrics;
    ordered_json flight;
    flight["after_s"] = seconds(f.transient_ns);
    flight["samples"] = f.samples;
    flight["reference"] = {{"airspeed_mps", f.reference.airspeed_mps},
                           {"altitude_m", f.reference.altitude_m},
                           {"heading_deg", deg(f.reference.heading_rad)}};
    flight["max_abs_altitude_error_m"] = f.max_abs_altitude_error_m;
    flight["rms_altitude_error_m"] = f.rms_altitude_error_m();
    flight["max_abs_airspeed_error_mps"] = f.max_abs_airspeed_error_mps;
    flight["rms_airspeed_error_mps"] = f.rms_airspeed_error_mps();
    flight["max_abs_heading_error_deg"] = deg(f.max_abs_heading_error_rad);
    flight["max_abs_bank_deg"] = deg(f.max_abs_bank_rad);
    flight["min_altitude_m"] = f.min_altitude_m;
    flight["max_altitude_m"] = f.max_altitude_m;
    j["flight"] = flight;
  }
  if (!r.diagnosers.empty()) j["diagnosis"] = diagnosis_summary(r);
  return j.dump(2) + "\n";
}

void write_summary(const std::string& dir, const config::Scenario& s, const RunResult& r) {
  write_text(dir + "/summary.json", summary_json(s, r));
}

void write_ended_early_summary(const std::string& dir, const config::Scenario& s,
                               const EndedEarly& ended) {
  ordered_json j;
  j["scenario"] = s.name;
  j["mode"] = ended.mode;
  j["verdict"] = ended.verdict;
  j["error"] = ended.error;
  if (!ended.failed_component.empty()) {
    j["failed_component"] = ended.failed_component;
    j["failed_step"] = ended.last_complete_step + 1;
  }
  j["steps"] = ended.last_complete_step;
  j["planned_steps"] = s.steps();
  j["sim_time_s"] = seconds(std::max<std::int64_t>(0, ended.last_complete_step) * s.dt_ns);
  j["last_complete_step"] = ended.last_complete_step;
  write_text(dir + "/summary.json", j.dump(2) + "\n");
}

std::string membership_changes_json(const config::Scenario& s,
                                    const std::vector<runtime::MembershipChange>& changes) {
  ordered_json all = ordered_json::array();
  for (const runtime::MembershipChange& c : changes) {
    ordered_json j;
    j["step"] = c.step;
    j["t_s"] = seconds(c.step * s.dt_ns);
    j["action"] = runtime::action_name(c.action);
    j["diagnoser"] = c.name;
    all.push_back(j);
  }
  return all.dump();
}

void write_diagnoser_changes(const std::string& dir, const config::Scenario& s,
                             const std::vector<runtime::MembershipChange>& changes) {
  if (s.diagnosers.empty()) return;
  std::string text = "step,t_s,action,diagnoser\n";
  for (const runtime::MembershipChange& c : changes) {
    char t[32];
    const auto end = std::to_chars(t, t + sizeof t, seconds(c.step * s.dt_ns)).ptr;  // as the CSVs
    text += std::to_string(c.step) + "," + std::string(t, end) + "," +
            runtime::action_name(c.action) + "," + c.name + "\n";
  }
  write_text(dir + "/diagnoser_changes.csv", text);
}

}  // namespace fdisim::run
