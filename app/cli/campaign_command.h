// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace fdisim::cli {

/// What CLI11 parses into for `campaign`, `campaign merge` and `report` (owned by main).
struct CampaignOptions {
  std::string file;
  std::string db;
  std::string shard = "0/1";
  int jobs = 0;
  int first = 0;  ///< only runs 0 .. first-1 (0: all)
  bool quiet = false;
  std::string merge_out;
  std::vector<std::string> merge_parts;
  std::string report_db;
  std::string report_out;
  bool no_plots = false;
  std::string criteria_file;  ///< judge with this campaign file's cells and criteria
  std::string export_worst;   ///< a cell (id or label): write its worst run to report_out
  std::string export_criterion;
  std::string verdicts_out;      ///< every verdict as TSV (the CI ratchet reads it)
  CLI::App* campaign = nullptr;  ///< set by add_campaign_command
  CLI::App* merge = nullptr;
};

/// `fdisim campaign FILE [--jobs N] [--shard i/n] [--db PATH]` and
/// `fdisim campaign merge OUT PART...` (docs/CAMPAIGNS.md). Returns the subcommand;
/// run_campaign_command() runs it once parsed (exit code: 0, 1 failed runs, 2 bad input,
/// 130 interrupted).
CLI::App* add_campaign_command(CLI::App& app, CampaignOptions& options);
int run_campaign_command(const CampaignOptions& options);

/// `fdisim report DB [--out DIR] [--no-plots] [--criteria FILE]` and
/// `fdisim report DB --export-worst CELL [--criterion KEY] --out FILE`.
CLI::App* add_report_command(CLI::App& app, CampaignOptions& options);
int run_report_command(const CampaignOptions& options);

}  // namespace fdisim::cli
