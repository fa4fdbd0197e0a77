// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace fdisim::cli {

struct ViewOptions {
  std::vector<std::string> run_dirs;  ///< one, or two overlaid
  int port = 0;                       ///< 0: any free port
  double for_s = 0;                   ///< > 0: stop after this many seconds (tests)
  std::string report_dir;             ///< report-run
  std::string report_out;
};

/// `fdisim view RUN_DIR [RUN_DIR2]`: serves the live view (app/view, docs/VIEW.md) of a finished
/// or running run directory, and a second one overlaid, on 127.0.0.1 until Ctrl-C.
CLI::App* add_view_command(CLI::App& app, ViewOptions& o);
int run_view_command(const ViewOptions& o);

/// `fdisim report-run RUN_DIR [--out FILE]`: writes RUN_DIR/report.html (app/view/run_report.h).
CLI::App* add_report_run_command(CLI::App& app, ViewOptions& o);
int run_report_run_command(const ViewOptions& o);

}  // namespace fdisim::cli
