// SPDX-License-Identifier: MIT
#include "app/plot/run_plots.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "app/plot/gnuplot_figure.h"
#include "config/diagnoser_kinds.h"
#include "numerics/units.h"

namespace fdisim::plot {
namespace {

using fdisim::numerics::kRadToDeg;

std::string need(const std::string& run_dir, const std::string& file) {
  const std::string path = run_dir + "/" + file;
  if (!std::filesystem::exists(path))
    throw std::runtime_error(path + ": missing (was the run recorded?)");
  return path;
}

Figure flight_figure(const std::string& run_dir, const config::Scenario& s) {
  const std::string state = need(run_dir, "aircraft_state.csv");
  Figure f;
  f.title = s.name + ": flight";
  f.panels.push_back({"altitude [m]", {{state, "altitude_m", "altitude"}}, {}});
  f.panels.push_back({"airspeed [m/s]", {{state, "airspeed_mps", "V_T"}}, {}});
  f.panels.push_back({"attitude [deg]",
                      {{state, "roll_rad", "roll", kRadToDeg},
                       {state, "pitch_rad", "pitch", kRadToDeg},
                       {state, "yaw_rad", "yaw", kRadToDeg}},
                      {}});
  f.panels.push_back({"rates [deg/s]",
                      {{state, "p_radps", "p", kRadToDeg},
                       {state, "q_radps", "q", kRadToDeg},
                       {state, "r_radps", "r", kRadToDeg}},
                      {}});
  return f;
}

Figure surfaces_figure(const std::string& run_dir, const config::Scenario& s) {
  const std::string position = need(run_dir, "surface_deflections.csv");
  const std::string command = need(run_dir, "actuator_commands.csv");
  const std::string truth = need(run_dir, "fault_truth.csv");
  Figure f;
  f.title = s.name + ": control surfaces (position, command; faulty 0/1)";
  for (const auto& surface : s.aircraft.surfaces) {
    Panel p{surface.name + " [deg]",
            {{command, surface.name + "_cmd_rad", "command", kRadToDeg},
             {position, surface.name + "_rad", "position", kRadToDeg},
             {truth, surface.name + "_faulty", "faulty", 1.0, true}},
            {}};
    f.panels.push_back(p);
  }
  return f;
}

Figure diagnosis_figure(const std::string& run_dir, const config::Scenario& s,
                        const config::DiagnoserSpec& d) {
  const std::string csv = need(run_dir, "diagnosis_" + d.name + ".csv");
  Figure f;
  f.title = s.name + ": diagnoser " + d.name + " (" + d.kind + ")";
  f.panels.push_back({"detection", {{csv, "fault_detected", "fault detected", 1.0, true}}, {}});
  f.panels.push_back({"target index (-1 none)",
                      {{csv, "isolated", "isolated", 1.0, true},
                       {csv, "under_test", "under test", 1.0, true},
                       {csv, "truth_target", "truth", 1.0, true}},
                      {}});
  const std::vector<std::string> columns = csv_columns(csv);
  const config::DiagnoserKind* kind = config::find_diagnoser_kind(d.kind);
  if (kind && !kind->plots.empty()) {
    for (const config::DiagnoserPlot& plot : kind->plots) {
      Panel p{plot.ylabel, {}, {}};
      for (const std::string& signal : plot.signals) {
        if (std::find(columns.begin(), columns.end(), signal) == columns.end()) continue;
        p.series.push_back({csv, signal, signal, plot.scale});
      }
      if (!p.series.empty()) f.panels.push_back(p);
    }
  } else {
    // The first signals, one panel each: a kind without a figure still shows something.
    for (std::size_t i = 4; i < columns.size() && f.panels.size() < 10; ++i) {
      f.panels.push_back({columns[i], {{csv, columns[i], columns[i]}}, {}});
    }
  }
  return f;
}

}  // namespace

std::vector<std::string> plot_run(const std::string& run_dir, const config::Scenario& s) {
  const std::string out = run_dir + "/plots";
  std::filesystem::create_directories(out);
  std::vector<std::string> written;
  auto draw = [&](const Figure& figure, const std::string& name) {
    const std::string png = out + "/" + name + ".png";
    render(figure, png);
    written.push_back(png);
  };
  draw(flight_figure(run_dir, s), "flight");
  draw(surfaces_figure(run_dir, s), "surfaces");
  for (const config::DiagnoserSpec& d : s.diagnosers) {
    draw(diagnosis_figure(run_dir, s, d), "diagnosis_" + d.name);
  }
  return written;
}

}  // namespace fdisim::plot
