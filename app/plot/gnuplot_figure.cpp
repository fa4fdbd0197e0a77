// SPDX-License-Identifier: MIT
#include "app/plot/gnuplot_figure.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace fdisim::plot {
namespace {

// gnuplot single-quoted strings: only the quote itself needs escaping (doubled).
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

std::string shell_quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string number(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

void write_panel(std::ostream& gp, const Panel& panel, bool last) {
  gp << "set ylabel " << quoted(panel.ylabel) << "\n";
  gp << (last ? "set xlabel 't [s]'\nset format x '%g'\n" : "unset xlabel\nset format x ''\n");
  gp << "plot ";
  bool first = true;
  for (const Series& s : panel.series) {
    if (!first) gp << ", \\\n     ";
    first = false;
    const std::string label = s.label.empty() ? s.column : s.label;
    gp << quoted(s.csv) << " using (column('t_s')):(column(" << quoted(s.column) << ")*"
       << number(s.scale) << ") with " << (s.steps ? "steps" : "lines") << " lw 1.5 title "
       << quoted(label);
  }
  for (const Line& l : panel.lines) {
    if (!first) gp << ", \\\n     ";
    first = false;
    gp << number(l.value) << " with lines dt 2 lc rgb 'black' title " << quoted(l.label);
  }
  gp << "\n";
}

}  // namespace

std::vector<std::string> csv_columns(const std::string& csv) {
  std::ifstream in(csv);
  std::string line;
  std::vector<std::string> columns;
  if (!in || !std::getline(in, line)) return columns;
  std::stringstream s(line);
  for (std::string cell; std::getline(s, cell, ',');) columns.push_back(cell);
  return columns;
}

void render(const Figure& figure, const std::string& png) {
  if (figure.panels.empty()) throw std::invalid_argument(png + ": a figure needs a panel");
  const std::string script = png + ".gp";
  {
    std::ofstream gp(script);
    const int height = figure.panel_height_px * static_cast<int>(figure.panels.size()) + 60;
    gp << "# fdisim figure: gnuplot " << quoted(script) << " redraws " << quoted(png) << "\n";
    gp << "set terminal pngcairo size " << figure.width_px << "," << height << " font 'sans,9'\n";
    gp << "set output " << quoted(png) << "\n";
    gp << "set datafile separator ','\n";
    gp << "set termoption noenhanced\n";  // names with '_' stay as they are
    gp << "set grid\nset key outside right top\nset lmargin 12\nset rmargin 28\n";
    gp << "set multiplot layout " << figure.panels.size() << ",1 title " << quoted(figure.title)
       << "\n";
    for (std::size_t i = 0; i < figure.panels.size(); ++i) {
      write_panel(gp, figure.panels[i], i + 1 == figure.panels.size());
    }
    gp << "unset multiplot\n";
    if (!gp) throw std::runtime_error(script + ": write failed");
  }
  const std::string command = "gnuplot " + shell_quoted(script) + " 2>&1";
  std::FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot start gnuplot for " + png);
  std::string output;
  char buffer[512];
  while (std::fgets(buffer, sizeof buffer, pipe)) output += buffer;
  const int status = ::pclose(pipe);
  if (status != 0) {
    throw std::runtime_error(png +
                             ": gnuplot failed (is gnuplot-nox installed? deploy/setup.sh "
                             "installs it): " +
                             output);
  }
}

}  // namespace fdisim::plot
