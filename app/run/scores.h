// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

#include "app/run/simulation.h"
#include "components/assembly.h"
#include "components/record/run_scoring.h"
#include "config/scenario.h"
#include "runtime/membership.h"

// The scoring step of a run (components/record/run_scoring.h) set up from the scenario: the
// in-process run feeds it as the recorder records, a launched run's coordinator feeds it from
// the recorder's files once every member has finished.
namespace fdisim::run {

/// The scoring of a run of `scenario`: its faults, its autopilot's reference, each diagnoser's
/// targets (`names`, scenario order) and the intervals `membership` has it present.
record::RunScoring make_scoring(const config::Scenario& scenario,
                                const std::vector<assembly::DiagnoserNames>& names,
                                const runtime::Membership& membership);

/// Puts what `scoring` found into `result` (has_metrics, metrics, diagnosers) when anything
/// was recorded; leaves it as it is otherwise.
void add_scores(const config::Scenario& scenario, const record::RunScoring& scoring,
                const runtime::Membership& membership, RunResult& result);

/// Scores a finished run from the files its recorder wrote into `dir` (builds each
/// diagnoser once to learn its targets) and puts the scores into `result`; false, `result`
/// unchanged, when `dir` holds no recording. Throws std::runtime_error for unreadable files.
bool score_run_directory(const std::string& dir, const config::Scenario& scenario,
                         const runtime::Membership& membership, const model::TrimPoint& trim,
                         RunResult& result);

}  // namespace fdisim::run
