// SPDX-License-Identifier: MIT
#include "app/run/scores.h"

#include <fstream>

#include "components/record/record_replay.h"

namespace fdisim::run {

record::RunScoring make_scoring(const config::Scenario& s,
                                const std::vector<assembly::DiagnoserNames>& names,
                                const runtime::Membership& membership) {
  record::FlightMetrics metrics;
  metrics.reference = s.autopilot.reference;
  std::vector<record::RunScoring::Diagnoser> diagnosers;
  for (const assembly::DiagnoserNames& d : names) {
    diagnosers.push_back({d.name, d.targets, membership.intervals(d.name)});
  }
  return record::RunScoring(metrics, assembly::scored_faults(s), std::move(diagnosers));
}

void add_scores(const config::Scenario& s, const record::RunScoring& scoring,
                const runtime::Membership& membership, RunResult& result) {
  if (!scoring.recorded()) return;
  result.has_metrics = true;
  result.metrics = scoring.metrics();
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
  record::RunScoring scoring = make_scoring(s, names, membership);
  std::vector<std::string> diagnosers;
  for (const config::DiagnoserSpec& d : s.diagnosers) diagnosers.push_back(d.name);
  if (!record::replay_recorded_files(dir, s.dt_ns, diagnosers, scoring)) return false;
  add_scores(s, scoring, membership, result);
  return true;
}

}  // namespace fdisim::run
