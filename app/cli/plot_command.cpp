// SPDX-License-Identifier: MIT
#include "app/cli/plot_command.h"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include <CLI/CLI.hpp>

#include "app/plot/run_plots.h"
#include "config/config_error.h"
#include "config/scenario.h"

namespace fdisim::cli {

CLI::App* add_plot_command(CLI::App& app, std::string& run_dir) {
  CLI::App* plot = app.add_subcommand(
      "plot", "Draw the standard figures (PNG, gnuplot) of a run directory into RUN_DIR/plots");
  plot->add_option("run_dir", run_dir, "A run directory written by `fdisim run`")->required();
  return plot;
}

int run_plot_command(const std::string& run_dir, bool quiet) {
  const std::string scenario_file = run_dir + "/scenario.yaml";
  if (!std::filesystem::exists(scenario_file)) {
    throw std::invalid_argument(run_dir + ": not a run directory (no scenario.yaml)");
  }
  const config::Scenario scenario = config::load_scenario(scenario_file);
  for (const std::string& png : plot::plot_run(run_dir, scenario)) {
    if (!quiet) std::printf("wrote %s\n", png.c_str());
  }
  return 0;
}

}  // namespace fdisim::cli
