// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "app/campaign/campaign_db.h"

// `fdisim report`: the comparison of the schemes of a campaign database across fault classes.
namespace fdisim::campaign {

/// One cell of the comparison: one scheme (diagnoser instance) on one fault class.
struct Cell {
  std::string diagnoser;
  std::string fault_class;
  int faults = 0;  ///< scored faults (runs) behind the cell
  int detected = 0;
  int detected_at_start = 0;  ///< detections with delay 0: the alarm was up when the fault began
  int isolable = 0;           ///< faults whose target the scheme can isolate
  int isolated_correctly = 0;
  std::vector<double> detection_delays_s;  ///< of the detected faults, ascending
  std::vector<double> isolation_delays_s;  ///< of the correct isolations, ascending
  /// Of the isolable faults the scheme raised an alarm for: the longest stretch without the
  /// right target isolated (README "Scoring"), ascending, and the sum of their shares of the
  /// faulted time isolated right (the mean is over ambiguities_s.size()).
  std::vector<double> ambiguities_s;
  double correct_share_sum = 0.0;
  int false_alarms = 0;  ///< in the class's runs
  double fault_free_s = 0.0;
  double alarm_s = 0.0;  ///< of the fault-free time, in alarm
};

struct Report {
  std::string campaign;
  int runs = 0;
  int failed = 0;
  std::vector<std::string> diagnosers;  ///< in name order
  std::vector<std::string> classes;     ///< in name order
  std::vector<Cell> cells;              ///< classes x diagnosers, class-major
  const Cell& cell(const std::string& fault_class, const std::string& diagnoser) const;
  std::vector<StepCostRow> costs;
  std::vector<std::pair<int, std::string>> failures;  ///< run index, error
  /// The pitch tracking of an MRAC campaign (ok runs), with each run's class (runs.fault_class).
  std::vector<std::pair<std::string, TrackingRow>> tracking;
};

/// Aggregates the database (ok runs only; failed runs are listed).
Report build_report(const Database& db);

/// The report as Markdown (figure links to `<name>.png` when with_figures).
std::string report_markdown(const Report& report, bool with_figures);

/// Writes out_dir/report.md and the PNGs (detection.png, isolation.png, delays.png; gnuplot),
/// returns the Markdown. Throws std::runtime_error when gnuplot fails.
std::string write_report(const Report& report, const std::string& out_dir, bool figures);

/// Runs gnuplot on `script` in `dir` (so that a kept .gp script names its files relatively).
/// Throws std::runtime_error naming `png` when gnuplot fails.
void run_gnuplot(const std::string& dir, const std::string& script, const std::string& png);

/// Quantile q in [0, 1] of ascending values (nearest rank); nullopt when empty.
std::optional<double> quantile(const std::vector<double>& ascending, double q);

}  // namespace fdisim::campaign
