// SPDX-License-Identifier: MIT
#include "app/campaign/campaign_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

namespace fdisim::campaign {
namespace {

namespace fs = std::filesystem;

std::string fixed(double x, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, x);
  return text;
}

std::string percent(int part, int whole) {
  if (whole == 0) return "-";
  return fixed(100.0 * part / whole, 0) + "% (" + std::to_string(part) + "/" +
         std::to_string(whole) + ")";
}

std::string delays(const std::vector<double>& v) {
  if (v.empty()) return "-";
  return fixed(*quantile(v, 0.5), 2) + " / " + fixed(*quantile(v, 0.95), 2) + " / " +
         fixed(v.back(), 2);
}

std::string isolation_text(const Cell& c) {
  if (c.faults == 0) return "-";
  if (c.isolable == 0) return "n/a";
  std::string text = percent(c.isolated_correctly, c.isolable);
  if (c.isolable < c.faults) text += " of isolable";
  return text;
}

std::string fa_rate(int count, double seconds, double alarm_s) {
  if (seconds <= 0.0) return "-";
  return fixed(count * 3600.0 / seconds, 1) + " (" + std::to_string(count) + " in " +
         fixed(seconds / 3600.0, 2) + " h; " + fixed(100.0 * alarm_s / seconds, 0) + "% in alarm)";
}

// A clustered bar chart: one cluster per fault class, one bar per scheme. Values NaN are
// drawn as missing (n/a or no data).
void bar_chart(const Report& r, const std::string& out_dir, const std::string& stem,
               const std::string& title, const std::string& ylabel, double (*value)(const Cell&)) {
  const fs::path dat = fs::path(out_dir) / (stem + ".dat");
  const fs::path gp = fs::path(out_dir) / (stem + ".gp");
  const fs::path png = fs::path(out_dir) / (stem + ".png");
  {
    std::ofstream d(dat);
    d << "class";
    for (const std::string& name : r.diagnosers) d << " " << name;
    d << "\n";
    for (const std::string& c : r.classes) {
      d << c;
      for (const std::string& name : r.diagnosers) {
        const double v = value(r.cell(c, name));
        d << " " << (std::isfinite(v) ? fixed(v, 4) : "NaN");
      }
      d << "\n";
    }
  }
  {
    std::ofstream g(gp);
    g << "set terminal pngcairo size 1200,480\nset output '" << stem << ".png'\n"
      << "set termoption noenhanced\nset title '" << title << "'\nset ylabel '" << ylabel << "'\n"
      << "set style data histograms\nset style histogram clustered gap 1\n"
      << "set style fill solid 0.8 border -1\nset boxwidth 0.9\nset grid ytics\n"
      << "set key outside right top\nset xtics rotate by -30\nset yrange [0:*]\n"
      << "set datafile missing 'NaN'\n"
      << "plot for [i=2:" << (r.diagnosers.size() + 1) << "] '" << stem << ".dat"
      << "' using i:xtic(1) title columnheader(i)\n";
  }
  run_gnuplot(out_dir, stem + ".gp", png.string());
}

double detection_rate(const Cell& c) { return c.faults ? 100.0 * c.detected / c.faults : NAN; }
double isolation_rate(const Cell& c) {
  return c.isolable ? 100.0 * c.isolated_correctly / c.isolable : NAN;
}
double median_detection(const Cell& c) {
  return c.detection_delays_s.empty() ? NAN : *quantile(c.detection_delays_s, 0.5);
}

// A table with one row per fault class and one column per scheme; cell(class, scheme) gives the
// text. fault_rows: leave out the combined classes of several-fault runs (`a+b`, a run's class
// only: each of its faults has its own class).
template <class CellText>
void class_table(std::ostringstream& md, const Report& r, CellText cell, bool fault_rows = false) {
  md << "| fault class |";
  for (const std::string& d : r.diagnosers) md << " " << d << " |";
  md << "\n| --- |";
  for (std::size_t i = 0; i < r.diagnosers.size(); ++i) md << " --- |";
  md << "\n";
  for (const std::string& c : r.classes) {
    if (fault_rows && c.find('+') != std::string::npos) continue;
    md << "| " << c << " |";
    for (const std::string& d : r.diagnosers) md << " " << cell(c, d) << " |";
    md << "\n";
  }
}

}  // namespace

void run_gnuplot(const std::string& dir, const std::string& script, const std::string& png) {
  const std::string command = "cd '" + dir + "' && gnuplot '" + script + "' 2>&1";
  std::FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot start gnuplot for " + png);
  std::string output;
  char buffer[512];
  while (std::fgets(buffer, sizeof buffer, pipe)) output += buffer;
  if (::pclose(pipe) != 0) {
    throw std::runtime_error(png +
                             ": gnuplot failed (deploy/setup.sh installs gnuplot-nox): " + output);
  }
}

std::optional<double> quantile(const std::vector<double>& v, double q) {
  if (v.empty()) return std::nullopt;
  const double rank = std::ceil(q * static_cast<double>(v.size()));
  const std::size_t i = static_cast<std::size_t>(std::max(1.0, rank)) - 1;
  return v[std::min(i, v.size() - 1)];
}

const Cell& Report::cell(const std::string& fault_class, const std::string& diagnoser) const {
  for (const Cell& c : cells) {
    if (c.fault_class == fault_class && c.diagnoser == diagnoser) return c;
  }
  throw std::out_of_range("no cell " + fault_class + " x " + diagnoser);
}

Report build_report(const Database& db) {
  Report r;
  if (const std::optional<CampaignRow> c = db.campaign()) r.campaign = c->name;
  std::map<int, std::string> class_of;
  std::set<std::string> classes;
  for (const RunRow& run : db.runs()) {
    ++r.runs;
    if (run.status != "ok") {
      ++r.failed;
      r.failures.emplace_back(run.index, run.error);
      continue;
    }
    class_of[run.index] = run.fault_class;
    classes.insert(run.fault_class);
  }
  // A several-fault run's class is its faults' classes joined (`a+b`): each fault's own class
  // has a row too, also when no run had it alone.
  const std::vector<ResultRow> results = db.results();
  for (const ResultRow& row : results) {
    if (class_of.count(row.run)) classes.insert(row.fault_class);
  }
  std::set<std::string> names;
  const std::vector<FalseAlarmRow> alarms = db.false_alarms();
  for (const FalseAlarmRow& f : alarms) names.insert(f.diagnoser);
  r.diagnosers.assign(names.begin(), names.end());
  r.classes.assign(classes.begin(), classes.end());
  for (const std::string& c : r.classes) {
    for (const std::string& d : r.diagnosers) {
      Cell cell;
      cell.diagnoser = d;
      cell.fault_class = c;
      r.cells.push_back(std::move(cell));
    }
  }
  auto cell = [&](const std::string& c, const std::string& d) -> Cell& {
    return const_cast<Cell&>(r.cell(c, d));
  };
  for (const ResultRow& row : results) {
    if (!class_of.count(row.run)) continue;
    Cell& c = cell(row.fault_class, row.diagnoser);
    ++c.faults;
    if (row.detected) {
      ++c.detected;
      if (row.alarm_at_start) ++c.detected_at_start;
      c.detection_delays_s.push_back(*row.detection_delay_s);
    }
    if (row.can_isolate) {
      ++c.isolable;
      if (row.isolation_correct) {
        ++c.isolated_correctly;
        c.isolation_delays_s.push_back(*row.isolation_delay_s);
      }
      if (row.detected || row.isolation_delay_s) {
        c.ambiguities_s.push_back(row.longest_ambiguity_s);
        c.correct_share_sum += row.correct_isolation_share;
      }
    }
  }
  for (const FalseAlarmRow& f : alarms) {
    const auto it = class_of.find(f.run);
    if (it == class_of.end()) continue;
    Cell& c = cell(it->second, f.diagnoser);
    c.false_alarms += f.count;
    c.fault_free_s += f.fault_free_s;
    c.alarm_s += f.alarm_s;
  }
  for (Cell& c : r.cells) {
    std::sort(c.detection_delays_s.begin(), c.detection_delays_s.end());
    std::sort(c.isolation_delays_s.begin(), c.isolation_delays_s.end());
    std::sort(c.ambiguities_s.begin(), c.ambiguities_s.end());
  }
  r.costs = db.step_costs();
  for (const TrackingRow& t : db.tracking()) {
    const auto it = class_of.find(t.run);
    if (it != class_of.end()) r.tracking.emplace_back(it->second, t);
  }
  return r;
}

namespace {

std::string spread(std::vector<double> v) {
  if (v.empty()) return "-";
  std::sort(v.begin(), v.end());
  char text[96];
  std::snprintf(text, sizeof text, "%.2g / %.2g / %.2g", *quantile(v, 0.5), *quantile(v, 0.95),
                v.back());
  return text;
}

// Per run class and controller: losses of control, rms, peak and settled error (issue 23).
void tracking_section(std::ostringstream& md, const Report& r) {
  md << "## Pitch tracking\n\nThe true pitch's error from the trim pitch (components/record/"
        "pitch_tracking.h): rms and peak from the first failure, settled = the largest error "
        "from 5 s after each failure; loss of control: |e| >= 0.1 rad at any time; `autopilot`: "
        "the same run flown without the MRAC. Median / p95 / max over the runs, in rad.\n\n"
        "| run class | controller | runs | lost | rms | peak | settled |\n"
        "| --- | --- | --- | --- | --- | --- | --- |\n";
  std::map<std::pair<std::string, std::string>, std::vector<const TrackingRow*>> groups;
  for (const auto& [c, t] : r.tracking) groups[{c, t.controller}].push_back(&t);
  for (const auto& [key, rows] : groups) {
    std::vector<double> rms, peak, settled;
    int lost = 0;
    for (const TrackingRow* t : rows) {
      rms.push_back(t->rms_rad);
      peak.push_back(t->peak_rad);
      if (t->settled_rad) settled.push_back(*t->settled_rad);
      lost += t->lost ? 1 : 0;
    }
    md << "| " << key.first << " | " << key.second << " | " << rows.size() << " | " << lost << " | "
       << spread(rms) << " | " << spread(peak) << " | " << spread(settled) << " |\n";
  }
  md << "\n";
}

}  // namespace

std::string report_markdown(const Report& r, bool with_figures) {
  std::ostringstream md;
  md << "# Campaign report: " << r.campaign << "\n\n";
  md << r.runs << " runs in the database, " << r.failed << " failed"
     << (r.failed ? " (listed at the end, left out of every table)" : "") << ".\n\n";
  md << "Definitions: README \"Scoring\" and docs/CAMPAIGNS.md. Rates count the faults of the "
        "class "
        "(one per run; every fault of a several-fault run in its own class); delays are median / "
        "p95 / max in seconds over the detected (resp. "
        "correctly "
        "isolated) faults; `n/a`: the scheme cannot isolate the class's targets (not in its "
        "target_names); `-`: no data. \"k at start\": k of the detections came at the scheme's "
        "first "
        "step after the fault began, i.e. its alarm was already up (see the false alarm "
        "table).\n\n";

  if (!r.tracking.empty()) tracking_section(md, r);
  if (r.diagnosers.empty()) {
    md << "No diagnoser in this campaign: no detection tables.\n";
  } else {
    md << "## Detection rate\n\n";
    class_table(
        md, r,
        [&](const std::string& c, const std::string& d) {
          const Cell& cell = r.cell(c, d);
          std::string text = percent(cell.detected, cell.faults);
          if (cell.detected_at_start > 0)
            text += ", " + std::to_string(cell.detected_at_start) + " at start";
          return text;
        },
        true);
    md << "\n## Correct isolation rate\n\n";
    class_table(
        md, r,
        [&](const std::string& c, const std::string& d) { return isolation_text(r.cell(c, d)); },
        true);
    md << "\n## Delays [s]: detection and correct isolation (median / p95 / max)\n\n"
          "| fault class | scheme | runs | detection | isolation |\n| --- | --- | --- | --- | --- "
          "|\n";
    for (const std::string& c : r.classes) {
      for (const std::string& d : r.diagnosers) {
        const Cell& cell = r.cell(c, d);
        if (cell.faults == 0) continue;
        md << "| " << c << " | " << d << " | " << cell.faults << " | "
           << delays(cell.detection_delays_s) << " | "
           << (cell.isolable ? delays(cell.isolation_delays_s) : "n/a") << " |\n";
      }
    }
    md << "\n## Ambiguity [s] and the share of the faulted time isolated right\n\nOver the "
          "isolable "
          "faults "
          "the scheme raised an alarm for: the longest stretch, from its first alarm to the "
          "fault's "
          "end, "
          "without the fault's own target isolated (a wrong isolation, none, a drop; median / p95 "
          "/ "
          "max), "
          "and the mean share of the fault's active time with its target isolated.\n\n"
          "| fault class | scheme | faults | ambiguity | isolated right |\n| --- | --- | --- | --- "
          "| "
          "--- |\n";
    for (const std::string& c : r.classes) {
      for (const std::string& d : r.diagnosers) {
        const Cell& cell = r.cell(c, d);
        if (cell.faults == 0 || !cell.isolable) continue;
        const std::size_t n = cell.ambiguities_s.size();
        const std::string share_text =
            n == 0 ? "-" : fixed(100.0 * cell.correct_share_sum / static_cast<double>(n), 0) + "%";
        md << "| " << c << " | " << d << " | " << cell.ambiguities_s.size() << " | "
           << delays(cell.ambiguities_s) << " | " << share_text << " |\n";
      }
    }
    md << "\n## False alarms per hour of fault-free flight\n\nFault-free flight: the diagnoser "
          "steps "
          "with no fault active and none awaiting its removal, in the runs of the class (before "
          "the "
          "fault; fault-free runs whole). A false alarm is an alarm onset there; an alarm that "
          "stays "
          "raised counts once, so the share of that time spent in alarm is given too.\n\n";
    struct Total {
      int count = 0;
      double seconds = 0.0;
      double alarm_s = 0.0;
    };
    std::map<std::string, Total> total;
    class_table(md, r, [&](const std::string& c, const std::string& d) {
      const Cell& cell = r.cell(c, d);
      total[d].count += cell.false_alarms;
      total[d].seconds += cell.fault_free_s;
      total[d].alarm_s += cell.alarm_s;
      return fa_rate(cell.false_alarms, cell.fault_free_s, cell.alarm_s);
    });
    md << "| **all** |";
    for (const std::string& d : r.diagnosers) {
      md << " " << fa_rate(total[d].count, total[d].seconds, total[d].alarm_s) << " |";
    }
    md << "\n\n## Cost per step\n\nWall time inside each scheme's step(), summed over every run of "
          "the database (timing: depends on the machine and its load, unlike everything above).\n\n"
          "| scheme | kind | steps | ns per step |\n| --- | --- | --- | --- |\n";
    for (const StepCostRow& c : r.costs) {
      md << "| " << c.diagnoser << " | " << c.kind << " | " << c.steps << " | "
         << fixed(c.steps ? static_cast<double>(c.total_ns) / static_cast<double>(c.steps) : 0.0, 0)
         << " |\n";
    }
    if (with_figures) {
      md << "\n## Figures\n\n![detection rate](detection.png)\n\n![correct isolation "
            "rate](isolation.png)"
            "\n\n![median detection delay](delays.png)\n";
    }
  }
  if (!r.failures.empty()) {
    md << "\n## Failed runs\n\n| run | error |\n| --- | --- |\n";
    for (const auto& [index, error] : r.failures) {
      std::string one_line = error;
      std::replace(one_line.begin(), one_line.end(), '\n', ' ');
      std::replace(one_line.begin(), one_line.end(), '|', '/');
      md << "| " << index << " | " << one_line << " |\n";
    }
  }
  return md.str();
}

std::string write_report(const Report& r, const std::string& out_dir, bool figures) {
  fs::create_directories(out_dir);
  const std::string md = report_markdown(r, figures);
  {
    std::ofstream out(fs::path(out_dir) / "report.md");
    out << md;
    if (!out) throw std::runtime_error(out_dir + "/report.md: write failed");
  }
  if (figures && !r.classes.empty() && !r.diagnosers.empty()) {
    bar_chart(r, out_dir, "detection", "Detection rate by fault class", "detected [%]",
              detection_rate);
    bar_chart(r, out_dir, "isolation", "Correct isolation rate (n/a: not drawn)",
              "isolated correctly [%]", isolation_rate);
    bar_chart(r, out_dir, "delays", "Median detection delay", "delay [s]", median_detection);
  }
  return md;
}

}  // namespace fdisim::campaign
