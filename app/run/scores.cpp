// SPDX-License-Identifier: MIT
#include "app/run/scores.h"

#include <algorithm>
#include <fstream>

#include "components/record/record_replay.h"
#include "model/rigid_body_state.h"

namespace fdisim::run {

record::RunScoring make_scoring(const config::Scenario& s,
                                const std::vector<assembly::DiagnoserNames>& names,
                                const runtime::Membership& membership,
                                const model::TrimPoint* trim) {
  record::FlightMetrics metrics;
  metrics.reference = s.autopilot.reference;
  std::vector<record::RunScoring::Diagnoser> diagnosers;
  for (const assembly::DiagnoserNames& d : names) {
    diagnosers.push_back({d.name, d.targets, membership.intervals(d.name)});
  }
  return record::RunScoring(metrics, assembly::scored_faults(s), std::move(diagnosers),
                            trim ? pitch_tracking_for(s, *trim) : std::nullopt);
}

std::optional<record::PitchTracking> pitch_tracking_for(const config::Scenario& s,
                                                        const model::TrimPoint& trim) {
  if (s.mrac.enabled && s.mrac.reference != "hold") return std::nullopt;
  record::PitchTracking::Params p;
  p.reference_rad = model::euler_321_rad(trim.state.q_NB).y();
  for (const config::FaultSpec& f : s.faults) {
    if (f.is_sensor_fault()) continue;
    for (const auto& surface : s.aircraft.surfaces) {
      if (surface.name == f.surface && surface.group == s.mrac.group) {
        p.failure_starts_ns.push_back(f.start_ns);
      }
    }
  }
  std::sort(p.failure_starts_ns.begin(), p.failure_starts_ns.end());
  return record::PitchTracking(p);
}

void add_scores(const config::Scenario& s, const record::RunScoring& scoring,
                const runtime::Membership& membership, RunResult& result) {
  if (!scoring.recorded()) return;
  result.has_metrics = true;
  result.metrics = scoring.metrics();
  result.tracking = scoring.tracking();
  result.diagnosers.clear();
  for (std::size_t i = 0; i < s.diagnosers.size(); ++i) {
    const config::DiagnoserSpec& d = s.diagnosers[i];
    result.diagnosers.push_back(
        {d.name, d.kind, scoring.scorers()[i], membership.intervals(d.name)});
  }
}

bool score_run_directory(const std::string& dir, const config::Scenario& s,
                         const runtime::Membership& membership, const model::TrimPoint& trim,
                         RunResult& result) {
  if (!std::ifstream(dir + "/" + record::kAircraftStateFile)) return false;  // nothing recorded
  const std::vector<assembly::DiagnoserNames> names = assembly::diagnoser_names(s, trim);
  record::RunScoring scoring = make_scoring(s, names, membership, &trim);
  std::vector<std::string> diagnosers;
  for (const config::DiagnoserSpec& d : s.diagnosers) diagnosers.push_back(d.name);
  if (!record::replay_recorded_files(dir, s.dt_ns, diagnosers, scoring)) return false;
  add_scores(s, scoring, membership, result);
  return true;
}

}  // namespace fdisim::run
