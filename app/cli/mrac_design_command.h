// SPDX-License-Identifier: MIT
// `fdisim mrac-design`: matching parameters of the output-feedback MRAC (Rupp Eq. 2.29).
#pragma once

#include <CLI/CLI.hpp>

namespace fdisim::cli {

/// Adds the `mrac-design` subcommand to `app`. Its callback does the work and prints, then
/// ends parsing with CLI::Success (exit 0); bad input ends it with CLI::ValidationError
/// (which fdisim's main turns into exit code 2).
void add_mrac_design_command(CLI::App& app);

}  // namespace fdisim::cli
