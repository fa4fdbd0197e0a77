// SPDX-License-Identifier: MIT
#pragma once

#include <functional>
#include <string>

#include "app/view/run_source.h"

// report.html: the live view's page with the run's data inline, one file that opens in a
// browser with no server (docs/VIEW.md). The CSVs are cut for display: only the columns the
// page draws, numbers to 5 significant digits, and at most about kReportRows rows per file
// (every n-th row, plus every row where a flag or a target index changes, so that no alarm,
// isolation or fault edge is lost).
namespace fdisim::view {

constexpr std::size_t kReportRows = 1500;

/// The CSV text `csv` cut for the report: `keep(column)` says which columns stay (t_s and
/// step always do); every `ceil(rows / max_rows)`-th row stays, and every row where a
/// discrete column (is_discrete_column) changes, with the row before it.
std::string decimate_csv(const std::string& csv, std::size_t max_rows,
                         const std::function<bool(const std::string&)>& keep);
/// fault_detected, isolated, under_test, truth_target, active_faults, <surface>_faulty.
bool is_discrete_column(const std::string& column);

/// The report of run directory `dir` (finished or not) as HTML text, with the page of
/// web_dir() and uPlot inline. Throws std::runtime_error when `dir` holds no recorded flight.
std::string report_html(const std::string& dir);

/// Writes report_html(dir) into `out` (default DIR/report.html) through a temporary file
/// renamed into place: never half-written. Returns the path written.
std::string write_report(const std::string& dir, const std::string& out = {});

/// What `fdisim run` and `fdisim launch` do before they commit a run directory: write its
/// report.html; never throws (a report must not fail a run). Returns "" when written or when
/// the run recorded no flight, else why not (e.g. the page is not installed).
std::string write_report_of_run(const std::string& dir) noexcept;

}  // namespace fdisim::view
