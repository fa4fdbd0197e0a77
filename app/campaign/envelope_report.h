// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

#include "app/campaign/campaign_criteria.h"
#include "app/campaign/campaign_db.h"

// The envelope part of `fdisim report`: the held-out discipline (purpose, seeds), each
// criterion against each cell, and the worst run of a cell as a scenario file.
namespace fdisim::campaign {

/// Markdown: purpose and seed range, a summary per criterion, then every verdict with its
/// figure and the worst run (index and scenario seed) to re-fly.
std::string envelope_markdown(const CampaignRow& campaign, const Judgement& judgement,
                              const Judged& judged, const std::vector<RunRow>& runs);

/// The cell named by its id (c1, c2, .. in report order) or its label.
const std::string& find_cell(const Judged& judged, const std::string& cell);

/// The verdict whose worst run a cell exports: the given criterion's (key, first match), else
/// the cell's first failed verdict, else its first verdict with a worst run. Throws
/// std::invalid_argument when the cell has none.
const Verdict& worst_verdict(const Judged& judged, const std::string& cell,
                             const std::string& criterion_key);

/// Writes run `run`'s resolved scenario to out_path as a scenario file that `fdisim run` flies
/// (the same run: same run id and fingerprint). It is read back from there first, so that a
/// relative path in it (sfdi weights:) that does not resolve from out_path's folder is
/// refused with nothing written. Throws std::invalid_argument.
void export_run(const std::vector<RunRow>& runs, int run, const std::string& out_path);

}  // namespace fdisim::campaign
