// SPDX-License-Identifier: MIT
#include "app/cli/mrac_plot_command.h"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>

#include "app/plot/gnuplot_figure.h"
#include "numerics/units.h"

namespace fdisim::cli {

namespace {

using fdisim::numerics::kRadToDeg;

// gnuplot's enhanced text turns '_' into a subscript: legends use spaces.
std::string label(std::string column) {
  if (column.size() > 4 && column.compare(column.size() - 4, 4, "_rad") == 0)
    column.resize(column.size() - 4);
  for (char& c : column) {
    if (c == '_') c = ' ';
  }
  return column;
}

struct Options {
  std::string run_dir;
  std::string compare_dir;
  std::string out;
};

void draw(const Options& o) {
  const std::string mrac_csv = o.run_dir + "/diagnosis_mrac.csv";
  if (!std::filesystem::exists(mrac_csv)) {
    throw std::invalid_argument(o.run_dir +
                                ": no diagnosis_mrac.csv (not a run with an mrac component)");
  }
  const std::string state = o.run_dir + "/aircraft_state.csv";
  plot::Figure f;
  f.title = "MRAC: " + std::filesystem::path(o.run_dir).filename().string();
  plot::Panel pitch{"pitch attitude [deg]", {{state, "pitch_rad", "pitch, MRAC", kRadToDeg}}, {}};
  if (!o.compare_dir.empty()) {
    pitch.series.push_back({o.compare_dir + "/aircraft_state.csv", "pitch_rad",
                            "pitch, " + std::filesystem::path(o.compare_dir).filename().string(),
                            kRadToDeg});
  }
  f.panels.push_back(pitch);
  f.panels.push_back({"MRAC, deviation from trim [deg]",
                      {{mrac_csv, "r", "r", kRadToDeg},
                       {mrac_csv, "y_m", "y m (reference model)", kRadToDeg},
                       {mrac_csv, "y", "y", kRadToDeg}},
                      {}});
  f.panels.push_back({"tracking error y - y_m [deg]", {{mrac_csv, "e", "e", kRadToDeg}}, {}});
  // v0 first, so that the positions of the surfaces that follow it are drawn on top.
  plot::Panel surfaces{
      "elevators [deg]", {{mrac_csv, "v0", "v0 (common command - trim)", kRadToDeg}}, {}};
  for (const std::string& c : plot::csv_columns(o.run_dir + "/surface_deflections.csv")) {
    if (c.rfind("elevator", 0) == 0)
      surfaces.series.push_back({o.run_dir + "/surface_deflections.csv", c, label(c), kRadToDeg});
  }
  f.panels.push_back(surfaces);
  plot::Panel theta{"adapting parameters", {}, {}};
  for (const std::string& c : plot::csv_columns(mrac_csv)) {
    if (c.rfind("theta_", 0) == 0 || c == "k") theta.series.push_back({mrac_csv, c, label(c), 1.0});
  }
  f.panels.push_back(theta);
  const std::string png = o.out.empty() ? o.run_dir + "/plots/mrac.png" : o.out;
  std::filesystem::create_directories(std::filesystem::absolute(png).parent_path());
  plot::render(f, png);
  std::printf("wrote %s\n", png.c_str());
}

}  // namespace

void add_mrac_plot_command(CLI::App& app) {
  auto opts = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "mrac-plot", "Draw the MRAC figure of a run (pitch, reference model, elevators, parameters)");
  cmd->add_option("run_dir", opts->run_dir, "A run directory of a scenario with an mrac component")
      ->required();
  cmd->add_option("--compare", opts->compare_dir,
                  "A second run whose pitch attitude goes on the first panel");
  cmd->add_option("--out", opts->out, "PNG to write (default RUN_DIR/plots/mrac.png)");
  // As mrac-design: runs in the callback; errors become a CLI error (exit 2), success exit 0.
  cmd->callback([opts]() {
    try {
      draw(*opts);
    } catch (const std::exception& e) {
      throw CLI::ValidationError("mrac-plot", e.what());
    }
    throw CLI::Success();
  });
}

}  // namespace fdisim::cli
