// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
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
/// targets (`names`, scenario order) and the intervals `membership` has it present; with
/// `trim`, the pitch tracking where the run can say (pitch_tracking_for).
record::RunScoring make_scoring(const config::Scenario& scenario,
                                const std::vector<assembly::DiagnoserNames>& names,
                                const runtime::Membership& membership,
                                const model::TrimPoint* trim = nullptr);

/// The pitch tracking of a run (issue 23): the trim pitch held through the failures of the
/// elevator group (the surfaces of components.mrac.group, its faults' starts), by the MRAC
/// with `reference: hold` or by the plain autopilot (no mrac). Absent for an MRAC with a step
/// or sine reference (its reference is not the trim pitch).
std::optional<record::PitchTracking> pitch_tracking_for(const config::Scenario& scenario,
                                                        const model::TrimPoint& trim);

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
