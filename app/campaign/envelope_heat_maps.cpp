// SPDX-License-Identifier: MIT
#include "app/campaign/envelope_heat_maps.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "app/campaign/campaign_report.h"

namespace fdisim::campaign {
namespace {

std::string fixed(double x, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, x);
  return text;
}

// "a=1..2,b=light" -> {"1..2", "light"}
std::vector<std::string> axis_values(const std::string& label) {
  std::vector<std::string> values;
  std::stringstream in(label);
  std::string part;
  while (std::getline(in, part, ',')) values.push_back(part.substr(part.find('=') + 1));
  return values;
}

std::string file_safe(std::string s) {
  for (char& c : s) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') c = '_';
  }
  return s;
}

// Each axis's values in the order the cells come (the cells are sorted by axis rank).
std::vector<std::vector<std::string>> values_per_axis(const Judged& judged, std::size_t axes) {
  std::vector<std::vector<std::string>> out(axes);
  for (const std::string& cell : judged.cells) {
    const std::vector<std::string> v = axis_values(cell);
    for (std::size_t a = 0; a < axes && a < v.size(); ++a) {
      if (std::find(out[a].begin(), out[a].end(), v[a]) == out[a].end()) out[a].push_back(v[a]);
    }
  }
  return out;
}

int index_of(const std::vector<std::string>& v, const std::string& x) {
  return static_cast<int>(std::find(v.begin(), v.end(), x) - v.begin());
}

}  // namespace

std::string short_figure(const Verdict& v) {
  if (!v.figure) return "-";
  const double x = *v.figure;
  const std::string& key = v.criterion.key;
  if (key.find("_rate") != std::string::npos) return fixed(100.0 * x, 0) + "%";
  if (key == "max_alarm_share") return fixed(100.0 * x, 1) + "%";
  if (key == "max_false_alarms_per_hour") return fixed(x, 1) + " /h";
  if (key == "max_misisolations") return fixed(x, 0);
  if (key == "min_isolated_share") return fixed(x, 2);
  if (key == "min_beats_autopilot_share") return fixed(100.0 * x, 0) + "%";
  if (key == "max_losses_of_control") return fixed(x, 0);
  if (key.size() > 4 && key.compare(key.size() - 4, 4, "_rad") == 0) {
    char text[32];
    std::snprintf(text, sizeof text, "%.2g", x);
    return text;
  }
  return std::isfinite(x) ? fixed(x, 2) + " s" : "never";
}

std::vector<std::string> write_heat_maps(const Judgement& j, const Judged& judged,
                                         const std::string& out_dir) {
  std::vector<std::string> pngs;
  const std::size_t axes = j.cells.size();
  if (axes > 2 || j.criteria.empty()) return pngs;
  const std::vector<std::vector<std::string>> values = values_per_axis(judged, axes);
  const std::vector<std::string> xs = axes >= 1 ? values[0] : std::vector<std::string>{"all"};
  const std::vector<std::string> ys = axes == 2 ? values[1] : std::vector<std::string>{""};

  // One map per diagnoser and criterion (key, class and limit), in verdict order.
  std::map<std::string, std::vector<const Verdict*>> maps;
  std::map<std::string, int> line_of;  // the criteria entry a name was given to
  std::vector<std::string> order;
  for (const Verdict& v : judged.verdicts) {
    std::string stem = "envelope-" + file_safe(v.diagnoser) + "-" + v.criterion.key +
                       (v.criterion.fault_class == "all" ? "" : "-" + v.criterion.fault_class);
    // The same criterion twice (another limit, other diagnosers): the entry's line tells them
    // apart.
    const auto first = line_of.emplace(stem, v.criterion.line).first;
    if (first->second != v.criterion.line) stem += "-line" + std::to_string(v.criterion.line);
    if (!maps.count(stem)) order.push_back(stem);
    maps[stem].push_back(&v);
  }
  for (const std::string& stem : order) {
    const std::vector<const Verdict*>& vs = maps[stem];
    const Criterion& c = vs.front()->criterion;
    {
      // x y state label: state 0 fail, 1 pass, 0.5 no data.
      std::ofstream d(std::filesystem::path(out_dir) / (stem + ".dat"));
      for (const Verdict* v : vs) {
        const std::vector<std::string> at =
            axes ? axis_values(v->cell) : std::vector<std::string>{"all"};
        const int x = index_of(xs, at[0]);
        const int y = axes == 2 ? index_of(ys, at[1]) : 0;
        const double state = !v->figure ? 0.5 : v->pass ? 1.0 : 0.0;
        d << x << " " << y << " " << state << " \"" << short_figure(*v) << "\"\n";
      }
    }
    std::ofstream g(std::filesystem::path(out_dir) / (stem + ".gp"));
    g << "set terminal pngcairo size " << (200 + 110 * xs.size()) << "," << (140 + 60 * ys.size())
      << " font 'sans,9'\nset output '" << stem << ".png'\n"
      << "set termoption noenhanced\n"
      << "set title '" << vs.front()->diagnoser << ": " << c.key << " (" << c.fault_class
      << "), limit " << config::format_number(c.limit) << "'\n"
      << "set palette defined (0 '#d9534f', 0.5 '#bbbbbb', 1 '#5cb85c')\nset cbrange [0:1]\n"
      << "unset colorbox\nset xrange [-0.5:" << xs.size() - 0.5
      << "]\nset yrange [-0.5:" << ys.size() - 0.5 << "]\n";
    g << "set xlabel '" << (axes >= 1 ? j.cells[0].name : "") << "'\nset xtics (";
    for (std::size_t i = 0; i < xs.size(); ++i) g << (i ? ", " : "") << "'" << xs[i] << "' " << i;
    g << ")\nset ylabel '" << (axes == 2 ? j.cells[1].name : "") << "'\nset ytics (";
    for (std::size_t i = 0; i < ys.size(); ++i) g << (i ? ", " : "") << "'" << ys[i] << "' " << i;
    g << ")\nplot '" << stem << ".dat' using 1:2:(0.5):(0.5):3 with boxxyerror fs solid 0.9 "
      << "lc palette notitle, '' using 1:2:4 with labels notitle\n";
    g.close();
    run_gnuplot(out_dir, stem + ".gp", stem + ".png");
    pngs.push_back(stem + ".png");
  }
  return pngs;
}

}  // namespace fdisim::campaign
