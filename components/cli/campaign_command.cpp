// SPDX-License-Identifier: MIT
#include "components/cli/campaign_command.h"

#include <atomic>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "components/campaign/campaign_db.h"
#include "components/campaign/campaign_file.h"
#include "components/campaign/campaign_report.h"
#include "components/campaign/campaign_runner.h"
#include "components/cli/progress.h"
#include "components/config/config_error.h"

namespace fdisim::cli {
namespace {

// Set by SIGINT; the runner polls it (a signal handler may only touch a lock-free atomic).
std::atomic<bool> g_interrupted{false};
extern "C" void on_sigint(int) { g_interrupted.store(true); }

struct CampaignArgs {
  std::string file;
  std::string db;
  std::string shard = "0/1";
  int jobs = 0;
  bool quiet = false;
  std::string merge_out;
  std::vector<std::string> merge_parts;
  std::string report_db;
  std::string report_out;
  bool no_plots = false;
};
CampaignArgs g_args;  // filled by CLI11 during parse (one command per process)
CLI::App* g_campaign = nullptr;
CLI::App* g_merge = nullptr;

void parse_shard(const std::string& text, int& i, int& n) {
  const std::size_t slash = text.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument("");
    std::size_t used = 0;
    i = std::stoi(text.substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument("");
    const std::string rest = text.substr(slash + 1);
    n = std::stoi(rest, &used);
    if (used != rest.size()) throw std::invalid_argument("");
  } catch (const std::exception&) {
    throw std::invalid_argument("--shard: expected i/n (e.g. 0/2), found '" + text + "'");
  }
  if (n < 1 || i < 0 || i >= n) {
    throw std::invalid_argument("--shard: expected i/n with 0 <= i < n, found '" + text + "'");
  }
}

int merge_command() {
  campaign::Database out(g_args.merge_out);
  for (const std::string& part : g_args.merge_parts) out.merge_from(part);
  const std::size_t runs = out.recorded_runs().size();
  std::printf("merged %zu part(s) into %s: %zu runs\n", g_args.merge_parts.size(),
              g_args.merge_out.c_str(), runs);
  return 0;
}

}  // namespace

CLI::App* add_campaign_command(CLI::App& app) {
  g_campaign = app.add_subcommand(
      "campaign", "Run a Monte Carlo campaign in this process (threads) into a SQLite database; "
                  "re-running resumes (docs/CAMPAIGNS.md)");
  g_campaign->add_option("file", g_args.file, "Campaign file (YAML), e.g. deploy/campaigns/all-schemes.yaml");
  g_campaign->add_option("--db", g_args.db, "Database to write (default: <campaign name>.sqlite)");
  g_campaign->add_option("--jobs,-j", g_args.jobs, "Worker threads (default: the hardware's cores)")
      ->check(CLI::Range(1, 1024));
  g_campaign->add_option("--shard", g_args.shard,
                         "Run only the runs with index % n == i (i/n, e.g. 1/4), for one machine of several");
  g_campaign->add_flag("-q,--quiet", g_args.quiet, "No progress and no summary line");
  g_merge = g_campaign->add_subcommand("merge", "Union shard databases of one campaign into OUT");
  g_merge->add_option("out", g_args.merge_out, "Database to write (created if absent)")->required();
  g_merge->add_option("parts", g_args.merge_parts, "Shard databases")->required()->check(CLI::ExistingFile);
  return g_campaign;
}

int run_campaign_command() {
  if (*g_merge) return merge_command();
  if (g_args.file.empty()) throw std::invalid_argument("campaign: a campaign FILE is required (see --help)");
  // Installed first: a Ctrl-C while the campaign file is read (a few seconds on a loaded
  // machine) must stop the command too, also when the shell started it with SIGINT ignored.
  g_interrupted = false;
  std::signal(SIGINT, on_sigint);
  campaign::RunnerOptions options;
  parse_shard(g_args.shard, options.shard_index, options.shard_count);
  options.jobs = g_args.jobs;
  campaign::Campaign c = campaign::load_campaign(g_args.file);  // ConfigError: bad input
  const std::string db_path = g_args.db.empty() ? c.name + ".sqlite" : g_args.db;
  campaign::Database db(db_path);
  if (g_interrupted) return 130;
  options.stop = &g_interrupted;
  Progress progress("campaign " + c.name, g_args.quiet);
  options.progress = [&](int done, int total) { progress.update(done, total); };
  const campaign::RunnerSummary s = campaign::run_campaign(c, db, options);
  std::signal(SIGINT, SIG_DFL);
  if (!g_args.quiet) {
    std::printf("campaign %s, shard %d/%d: %d runs, %d already in %s, %d run now (%d failed)%s\n",
                c.name.c_str(), options.shard_index, options.shard_count, s.in_shard, s.skipped,
                db_path.c_str(), s.ran, s.failed,
                s.interrupted ? "; interrupted: run the same command again to resume" : "");
  }
  if (s.interrupted) return 130;
  return s.failed > 0 ? 1 : 0;
}

CLI::App* add_report_command(CLI::App& app) {
  CLI::App* report = app.add_subcommand(
      "report", "Print and write (Markdown, PNG) the comparison of the schemes of a campaign database");
  report->add_option("db", g_args.report_db, "Campaign database (fdisim campaign --db)")
      ->required()->check(CLI::ExistingFile);
  report->add_option("--out", g_args.report_out, "Folder for report.md and the figures (default: <db>-report)");
  report->add_flag("--no-plots", g_args.no_plots, "Markdown only, no gnuplot figures");
  return report;
}

int run_report_command() {
  const campaign::Database db(g_args.report_db);
  if (!db.campaign()) throw std::invalid_argument(g_args.report_db + ": not a campaign database");
  std::string out = g_args.report_out;
  if (out.empty()) {
    out = g_args.report_db;
    const std::size_t dot = out.rfind(".sqlite");
    if (dot != std::string::npos) out.erase(dot);
    out += "-report";
  }
  const std::string md = campaign::write_report(campaign::build_report(db), out, !g_args.no_plots);
  std::cout << md << "\nwritten: " << out << "/report.md\n";
  return 0;
}

}  // namespace fdisim::cli
