// SPDX-License-Identifier: MIT
#pragma once

#include <string>

namespace CLI {
class App;
}

namespace fdisim::cli {

/// `fdisim plot RUN_DIR`: the standard figures of a recorded run (app/plot/run_plots.h).
/// Returns the subcommand; run_plot_command() runs it once parsed.
CLI::App* add_plot_command(CLI::App& app, std::string& run_dir);

/// Draws the figures of run_dir (its resolved scenario.yaml says what ran) and prints their
/// paths unless quiet. Throws std::invalid_argument when run_dir is not a run directory,
/// std::runtime_error when a figure cannot be drawn.
int run_plot_command(const std::string& run_dir, bool quiet);

}  // namespace fdisim::cli
