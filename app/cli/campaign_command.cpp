// SPDX-License-Identifier: MIT
#include "app/cli/campaign_command.h"

#include <atomic>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "app/campaign/campaign_criteria.h"
#include "app/campaign/campaign_db.h"
#include "app/campaign/campaign_file.h"
#include "app/campaign/campaign_report.h"
#include "app/campaign/campaign_runner.h"
#include "app/campaign/envelope_heat_maps.h"
#include "app/campaign/envelope_report.h"
#include "app/cli/progress.h"
#include "config/config_error.h"
#include "config/yaml_reader.h"

namespace fdisim::cli {
namespace {

// Set by SIGINT; the runner polls it (a signal handler may only touch a lock-free atomic).
std::atomic<bool> g_interrupted{false};
extern "C" void on_sigint(int) { g_interrupted.store(true); }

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

int merge_command(const CampaignOptions& o) {
  campaign::Database out(o.merge_out);
  for (const std::string& part : o.merge_parts) out.merge_from(part);
  const std::size_t runs = out.recorded_runs().size();
  std::printf("merged %zu part(s) into %s: %zu runs\n", o.merge_parts.size(), o.merge_out.c_str(),
              runs);
  return 0;
}

}  // namespace

CLI::App* add_campaign_command(CLI::App& app, CampaignOptions& o) {
  o.campaign = app.add_subcommand(
      "campaign",
      "Run a Monte Carlo campaign in this process (threads) into a SQLite database; "
      "re-running resumes (docs/CAMPAIGNS.md)");
  o.campaign->add_option("file", o.file,
                         "Campaign file (YAML), e.g. deploy/campaigns/all-schemes.yaml");
  o.campaign->add_option("--db", o.db, "Database to write (default: <campaign name>.sqlite)");
  o.campaign
      ->add_option("--first", o.first,
                   "Run only the first N runs (drawn as the whole campaign draws them)")
      ->check(CLI::PositiveNumber);
  o.campaign->add_option("--jobs,-j", o.jobs, "Worker threads (default: the hardware's cores)")
      ->check(CLI::Range(1, 1024));
  o.campaign->add_option(
      "--shard", o.shard,
      "Run only the runs with index % n == i (i/n, e.g. 1/4), for one machine of several");
  o.campaign->add_flag("-q,--quiet", o.quiet, "No progress and no summary line");
  o.merge = o.campaign->add_subcommand("merge", "Union shard databases of one campaign into OUT");
  o.merge->add_option("out", o.merge_out, "Database to write (created if absent)")->required();
  o.merge->add_option("parts", o.merge_parts, "Shard databases")
      ->required()
      ->check(CLI::ExistingFile);
  return o.campaign;
}

int run_campaign_command(const CampaignOptions& o) {
  if (*o.merge) return merge_command(o);
  if (o.file.empty())
    throw std::invalid_argument("campaign: a campaign FILE is required (see --help)");
  // Installed first: a Ctrl-C while the campaign file is read (a few seconds on a loaded
  // machine) must stop the command too, also when the shell started it with SIGINT ignored.
  g_interrupted = false;
  std::signal(SIGINT, on_sigint);
  campaign::RunnerOptions options;
  parse_shard(o.shard, options.shard_index, options.shard_count);
  options.jobs = o.jobs;
  options.first = o.first;
  campaign::Campaign c = campaign::load_campaign(o.file);  // ConfigError: bad input
  const std::string db_path = o.db.empty() ? c.name + ".sqlite" : o.db;
  campaign::Database db(db_path);
  if (g_interrupted) return 130;
  options.stop = &g_interrupted;
  Progress progress("campaign " + c.name, o.quiet);
  options.progress = [&](int done, int total) { progress.update(done, total); };
  const campaign::RunnerSummary s = campaign::run_campaign(c, db, options);
  std::signal(SIGINT, SIG_DFL);
  if (!o.quiet) {
    std::printf("campaign %s, shard %d/%d: %d runs, %d already in %s, %d run now (%d failed)%s\n",
                c.name.c_str(), options.shard_index, options.shard_count, s.in_shard, s.skipped,
                db_path.c_str(), s.ran, s.failed,
                s.interrupted ? "; interrupted: run the same command again to resume" : "");
  }
  if (s.interrupted) return 130;
  return s.failed > 0 ? 1 : 0;
}

CLI::App* add_report_command(CLI::App& app, CampaignOptions& o) {
  CLI::App* report = app.add_subcommand(
      "report",
      "Print and write (Markdown, PNG) the comparison of the schemes of a campaign database");
  report->add_option("db", o.report_db, "Campaign database (fdisim campaign --db)")
      ->required()
      ->check(CLI::ExistingFile);
  report->add_option("--out", o.report_out,
                     "Folder for report.md and the figures (default: <db>-report)");
  report->add_flag("--no-plots", o.no_plots, "Markdown only, no gnuplot figures");
  report
      ->add_option("--criteria", o.criteria_file,
                   "Judge with the purpose, cells and criteria of this campaign file (default: "
                   "the campaign file kept in the database)")
      ->check(CLI::ExistingFile);
  report->add_option("--export-worst", o.export_worst,
                     "Write the worst run of this cell (id c1.. or label) as a scenario file to "
                     "--out, for `fdisim run`");
  report->add_option("--verdicts", o.verdicts_out,
                     "Also write every verdict (cell, diagnoser, class, criterion, faults or runs, "
                     "figure, pass) as TSV to this file");
  report->add_option("--criterion", o.export_criterion,
                     "With --export-worst: the criterion whose worst run (default: the cell's "
                     "first failed one)");
  return report;
}

namespace {

// The cells and criteria: from --criteria FILE, else from the campaign file kept in the db.
campaign::Judgement judgement_for(const CampaignOptions& o, const campaign::CampaignRow& c) {
  if (!o.criteria_file.empty()) {
    config::check_config_file(o.criteria_file);  // a FIFO would block the read
    std::ifstream in(o.criteria_file, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return campaign::judgement_of_text(text.str(), o.criteria_file);
  }
  if (c.file_text.empty()) return {};
  return campaign::judgement_of_text(c.file_text, c.file_path + " (kept in the database)");
}

// One line per verdict; a cell without data has figure "-" and pass "-".
void write_verdicts(const campaign::Judged& judged, const std::string& path) {
  std::ofstream out(path);
  out << "cell\tdiagnoser\tclass\tcriterion\tn\tfigure\tpass\n";
  for (const campaign::Verdict& v : judged.verdicts) {
    out << v.cell << '\t' << v.diagnoser << '\t' << scope_label(v.criterion) << '\t'
        << v.criterion.key << '\t' << v.n << '\t' << (v.figure ? v.figure_text : "-") << '\t'
        << (v.figure ? (v.pass ? "pass" : "fail") : "-") << '\n';
  }
  out.flush();
  if (!out) throw std::runtime_error(path + ": cannot write the verdicts");
}

}  // namespace

int run_report_command(const CampaignOptions& o) {
  const campaign::Database db(o.report_db);
  const std::optional<campaign::CampaignRow> row = db.campaign();
  if (!row) throw std::invalid_argument(o.report_db + ": not a campaign database");
  const campaign::Judgement judgement = judgement_for(o, *row);
  const std::vector<campaign::RunRow> runs = db.runs();
  const campaign::Judged judged =
      campaign::judge(judgement, runs, db.results(), db.false_alarms(), db.tracking());
  if (!o.export_worst.empty()) {
    if (o.report_out.empty()) {
      throw std::invalid_argument("--export-worst: give the scenario file to write with --out");
    }
    const campaign::Verdict& v =
        campaign::worst_verdict(judged, o.export_worst, o.export_criterion);
    campaign::export_run(runs, v.worst_run, o.report_out);
    std::printf(
        "cell %s, %s %s (%s): worst run %d (seed %llu) written to %s\nfly it: fdisim run %s\n",
        v.cell.c_str(), v.diagnoser.c_str(), v.criterion.key.c_str(), v.figure_text.c_str(),
        v.worst_run, static_cast<unsigned long long>(v.worst_seed), o.report_out.c_str(),
        o.report_out.c_str());
    return 0;
  }
  if (!o.verdicts_out.empty()) write_verdicts(judged, o.verdicts_out);
  std::string out = o.report_out;
  if (out.empty()) {
    out = o.report_db;
    const std::size_t dot = out.rfind(".sqlite");
    if (dot != std::string::npos) out.erase(dot);
    out += "-report";
  }
  const std::string md = campaign::write_report(campaign::build_report(db), out, !o.no_plots);
  std::string envelope = campaign::envelope_markdown(*row, judgement, judged, runs);
  if (!o.no_plots) {
    const std::vector<std::string> maps = campaign::write_heat_maps(judgement, judged, out);
    if (!maps.empty()) envelope += "\n### Heat maps\n\n";
    for (const std::string& png : maps) envelope += "![" + png + "](" + png + ")\n\n";
  }
  std::ofstream(out + "/report.md", std::ios::app) << envelope;
  std::cout << md << envelope << "\nwritten: " << out << "/report.md\n";
  return 0;
}

}  // namespace fdisim::cli
