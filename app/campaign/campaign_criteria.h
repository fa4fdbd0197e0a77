// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "app/campaign/campaign_db.h"
#include "app/campaign/campaign_file.h"
#include "config/yaml_reader.h"

// Acceptance criteria as data (docs/CAMPAIGNS.md, Cells and criteria): a campaign's runs cut
// into envelope cells, each criterion judged per cell and diagnoser from the database's rows.
namespace fdisim::campaign {

/// Reads `purpose`, `cells` and `criteria` of a campaign file's root map (the other keys are
/// left to the caller). `classes`: the campaign's fault classes, which a criterion's `class`
/// must name (or `all`); empty: not checked. Throws config::ConfigError.
Judgement read_judgement(config::MapReader& root, const std::vector<std::string>& classes);

/// The judgement of a campaign file's text (as kept in the database): the same keys, nothing
/// else read. `source` names the text in messages.
Judgement judgement_of_text(const std::string& text, const std::string& source);

/// A run's place in the envelope, read from its resolved scenario (runs.scenario_yaml).
struct RunPoint {
  double airspeed_mps = 0.0;
  double altitude_m = 0.0;
  double duration_s = 0.0;
  std::string turbulence;  ///< none, light, moderate, severe, W20=<m/s> or sigma
  int faults = 0;
};
RunPoint run_point(const std::string& scenario_yaml);

/// The cell a run falls in, e.g. "airspeed_mps=24..28,turbulence=light" ("all" without axes).
/// A value below the first edge is "<24", above the last ">36"; the last bin includes its end.
std::string cell_label(const std::vector<CellAxis>& axes, const RunPoint& point);

/// What a criterion is judged on, as reports print it: its fault class, and its turbulence
/// levels when it names some ("all in moderate", "aileron-stuck in none/light").
std::string scope_label(const Criterion& criterion);

/// One criterion judged on one cell for one diagnoser.
struct Verdict {
  std::string cell;
  std::string diagnoser;
  Criterion criterion;
  int n = 0;                     ///< faults (or runs, for false alarms) behind the figure
  std::optional<double> figure;  ///< absent: no data in the cell
  bool pass = false;             ///< meaningful when figure is set
  std::string figure_text;
  int worst_run = -1;  ///< the run that did worst on it (-1: none stands out)
  std::uint64_t worst_seed = 0;
};

struct Judged {
  std::vector<std::string> cells;  ///< in axis order (bins ascending, turbulence none..severe)
  std::vector<Verdict> verdicts;   ///< cell-major, then diagnoser, then criterion
};

/// Judges every criterion on every cell and diagnoser (ok runs only): the detection criteria
/// on each diagnoser's results and false alarms, the tracking criteria (max_losses_of_control,
/// max_peak_error_rad, min_beats_autopilot_share, pNN_settled_error_rad) on each controller's
/// `tracking` rows (the autopilot twin's rows are the yardstick of min_beats_autopilot_share).
Judged judge(const Judgement& judgement, const std::vector<RunRow>& runs,
             const std::vector<ResultRow>& results, const std::vector<FalseAlarmRow>& alarms,
             const std::vector<TrackingRow>& tracking = {});

}  // namespace fdisim::campaign
