// SPDX-License-Identifier: MIT
#include "app/campaign/envelope_report.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "config/config_error.h"
#include "config/scenario.h"
#include "config/yaml_reader.h"

namespace fdisim::campaign {
namespace {

std::string cell_id(const Judged& judged, const std::string& label) {
  for (std::size_t i = 0; i < judged.cells.size(); ++i) {
    if (judged.cells[i] == label) return "c" + std::to_string(i + 1);
  }
  return "?";
}

std::string limit_text(const Criterion& c) {
  const bool rate = c.key.find("_rate") != std::string::npos || c.key == "max_alarm_share" ||
                    c.key == "min_beats_autopilot_share";
  const std::string op = c.key.rfind("min_", 0) == 0 ? ">= " : "<= ";
  if (rate) return op + config::format_number(100.0 * c.limit) + "%";
  const bool radians = c.key.size() > 4 && c.key.compare(c.key.size() - 4, 4, "_rad") == 0;
  if (radians) return op + config::format_number(c.limit) + " rad";
  if (c.percentile > 0.0) return op + config::format_number(c.limit) + " s";
  if (c.key == "max_false_alarms_per_hour") return op + config::format_number(c.limit) + " /h";
  return op + config::format_number(c.limit);
}

std::string result_text(const Verdict& v) {
  if (!v.figure) return "no data";
  return v.pass ? "pass" : "**FAIL**";
}

std::string worst_text(const Verdict& v) {
  if (v.worst_run < 0) return "-";
  return "run " + std::to_string(v.worst_run) + " (seed " + std::to_string(v.worst_seed) + ")";
}

}  // namespace

std::string envelope_markdown(const CampaignRow& campaign, const Judgement& j, const Judged& judged,
                              const std::vector<RunRow>& runs) {
  std::ostringstream md;
  md << "\n## Envelope: held-out discipline, cells and criteria\n\n";
  int first = -1;
  int last = -1;
  int ok = 0;
  for (const RunRow& r : runs) {
    if (first < 0 || r.index < first) first = r.index;
    last = std::max(last, r.index);
    ok += r.status == "ok" ? 1 : 0;
  }
  md << "- purpose: **"
     << (j.purpose.empty() ? "not stated (give `purpose: tuning` or `purpose: validation`)"
                           : j.purpose)
     << "**";
  if (j.purpose == "validation") md << " (no scheme default may be tuned on these runs)";
  for (std::size_t i = 0; i < j.held_out_from.size(); ++i) {
    md << (i ? ", " : "; held out from the tuning campaign(s) ") << "`" << j.held_out_from[i]
       << "`";
  }
  md << "\n- campaign `" << campaign.name << "`, file `" << campaign.file_path << "` (hash "
     << campaign.file_hash << "), seed " << campaign.seed << ": run i draws from derive_seed("
     << campaign.seed << ", \"run-i\")\n";
  md << "- runs " << first << ".." << last << " recorded (" << runs.size() << " of "
     << campaign.runs << ", " << ok << " ok)\n";
  md << "- cells by: ";
  if (j.cells.empty()) md << "none (one cell, `all`)";
  for (std::size_t i = 0; i < j.cells.size(); ++i) {
    md << (i ? ", " : "") << j.cells[i].name;
    if (!j.cells[i].edges.empty()) {
      md << " (edges";
      for (double e : j.cells[i].edges) md << " " << config::format_number(e);
      md << ")";
    }
  }
  md << "\n\n";
  if (j.criteria.empty()) {
    md << "No criteria in the campaign file (`criteria:`, docs/CAMPAIGNS.md).\n";
    return md.str();
  }

  // Summary: per criterion (and diagnoser), how many cells pass.
  struct Tally {
    int pass = 0, fail = 0, none = 0;
    std::string failed_cells;
  };
  std::map<std::string, Tally> tally;
  std::vector<std::string> order;
  int pass = 0;
  int fail = 0;
  for (const Verdict& v : judged.verdicts) {
    const std::string key = v.diagnoser + "\x1f" + v.criterion.key + "\x1f" +
                            scope_label(v.criterion) + "\x1f" + limit_text(v.criterion);
    if (!tally.count(key)) order.push_back(key);
    Tally& t = tally[key];
    if (!v.figure) {
      ++t.none;
    } else if (v.pass) {
      ++t.pass;
      ++pass;
    } else {
      ++t.fail;
      ++fail;
      t.failed_cells += (t.failed_cells.empty() ? "" : " ") + cell_id(judged, v.cell);
    }
  }
  md << "Verdicts: " << pass << " pass, " << fail << " fail, over " << judged.cells.size()
     << " cells.\n\n";
  md << "| diagnoser | criterion | class | limit | cells pass | fail | no data | failed cells |\n"
     << "| --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const std::string& key : order) {
    std::vector<std::string> parts;
    std::stringstream in(key);
    std::string part;
    while (std::getline(in, part, '\x1f')) parts.push_back(part);
    const Tally& t = tally[key];
    md << "| " << parts[0] << " | " << parts[1] << " | " << parts[2] << " | " << parts[3] << " | "
       << t.pass << " | " << t.fail << " | " << t.none << " | "
       << (t.failed_cells.empty() ? "-" : t.failed_cells) << " |\n";
  }
  md << "\n| id | cell | diagnoser | criterion | class | limit | figure | result | worst run |\n"
     << "| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const Verdict& v : judged.verdicts) {
    md << "| " << cell_id(judged, v.cell) << " | " << v.cell << " | " << v.diagnoser << " | "
       << v.criterion.key << " | " << scope_label(v.criterion) << " | " << limit_text(v.criterion)
       << " | " << (v.figure ? v.figure_text : "-") << " | " << result_text(v) << " | "
       << worst_text(v) << " |\n";
  }
  md << "\nRe-fly a cell's worst run: `fdisim report DB --export-worst <id> --out run.yaml`, then "
        "`fdisim run run.yaml`.\n";
  return md.str();
}

const std::string& find_cell(const Judged& judged, const std::string& cell) {
  for (std::size_t i = 0; i < judged.cells.size(); ++i) {
    if (judged.cells[i] == cell || "c" + std::to_string(i + 1) == cell) return judged.cells[i];
  }
  std::string known;
  for (std::size_t i = 0; i < judged.cells.size() && i < 20; ++i) {
    known += (i ? ", " : "") + ("c" + std::to_string(i + 1)) + " " + judged.cells[i];
  }
  throw std::invalid_argument("--export-worst: no cell '" + cell + "' (cells: " + known +
                              (judged.cells.size() > 20 ? ", ..." : "") + ")");
}

const Verdict& worst_verdict(const Judged& judged, const std::string& cell,
                             const std::string& criterion_key) {
  const std::string& label = find_cell(judged, cell);
  const Verdict* failed = nullptr;
  const Verdict* any = nullptr;
  for (const Verdict& v : judged.verdicts) {
    if (v.cell != label || v.worst_run < 0) continue;
    if (!criterion_key.empty()) {
      if (v.criterion.key == criterion_key) return v;
      continue;
    }
    if (!failed && v.figure && !v.pass) failed = &v;
    if (!any) any = &v;
  }
  if (failed) return *failed;
  if (any) return *any;
  throw std::invalid_argument("cell " + label + " has no worst run" +
                              (criterion_key.empty() ? "" : " for " + criterion_key) +
                              " (nothing went wrong in it, or no data)");
}

void export_run(const std::vector<RunRow>& runs, int run, const std::string& out_path) {
  const RunRow* row = nullptr;
  for (const RunRow& r : runs) {
    if (r.index == run) row = &r;
  }
  if (!row) throw std::invalid_argument("no run " + std::to_string(run) + " in the database");
  try {
    (void)config::load_scenario_text(row->scenario_yaml, out_path);
  } catch (const config::ConfigError& e) {
    throw std::invalid_argument(
        "run " + std::to_string(run) + "'s scenario does not read from " + out_path +
        " (a relative path in it is taken from the base scenario's folder: write it into a "
        "folder beside the base's, e.g. one below deploy/): " +
        e.what());
  }
  const std::string tmp = out_path + ".part";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << "# Run " << run << " of a campaign (fdisim report --export-worst), resolved.\n"
        << row->scenario_yaml;
    if (!out) throw std::invalid_argument("cannot write " + tmp);
  }
  std::filesystem::rename(tmp, out_path);
}

}  // namespace fdisim::campaign
