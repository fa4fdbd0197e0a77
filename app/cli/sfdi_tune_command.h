// SPDX-License-Identifier: MIT
// `fdisim sfdi-tune`: the threshold tuning of the SFDI observer (SFDI Sec. 5.1, Eq. 10).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace fdisim::cli {

struct SfdiTuneOptions {
  std::vector<std::string> scenarios;  ///< fault-free scenarios with an `sfdi` diagnoser
  int runs = 2;                        ///< runs per scenario, seeds seed, seed + 1, ...
  std::uint64_t seed = 1000;
  double margin = 0.8;             ///< L_i = margin / max_k |r_bar_i(k)|
  std::string diagnoser = "sfdi";  ///< instance name in the scenarios
  std::string out;                 ///< weights file to write
};

/// Runs the fault-free scenarios in this process, collects the moving-averaged residuals
/// (filtered.<ch>) of the armed observer steps and returns the weights file's text (comment
/// lines name the runs and the max |r_bar_i|). `progress(i, n, what)` is called before each
/// run. Throws std::invalid_argument / std::runtime_error / config::ConfigError on bad input.
std::string sfdi_tune(const SfdiTuneOptions& options,
                      const std::function<void(int, int, const std::string&)>& progress = {});

/// Adds the `sfdi-tune` subcommand to `app` (ends parsing with CLI::Success, or
/// CLI::ValidationError on bad input).
void add_sfdi_tune_command(CLI::App& app);

}  // namespace fdisim::cli
