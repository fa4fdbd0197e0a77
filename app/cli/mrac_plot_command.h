// SPDX-License-Identifier: MIT
#pragma once

namespace CLI {
class App;
}

namespace fdisim::cli {

/// `fdisim mrac-plot RUN_DIR [--compare OTHER_RUN_DIR] [--out PNG]`: the MRAC figure of a run
/// with an mrac component (pitch attitude, reference and reference model; the common command
/// and the elevator positions; the adapting parameters), and with --compare the pitch attitude
/// of a second run (e.g. the plain-autopilot twin) on the first panel. Runs in its callback.
void add_mrac_plot_command(CLI::App& app);

}  // namespace fdisim::cli
