// SPDX-License-Identifier: MIT
#include "app/cli/view_command.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <thread>

#include <CLI/CLI.hpp>

#include "app/cli/stop_signals.h"
#include "app/view/run_report.h"
#include "app/view/view_server.h"

namespace fdisim::cli {

CLI::App* add_view_command(CLI::App& app, ViewOptions& o) {
  CLI::App* view = app.add_subcommand(
      "view",
      "Serve the live web view of a run directory (finished or being written), and of a second "
      "one overlaid, on 127.0.0.1 (docs/VIEW.md)");
  view->add_option("run_dirs", o.run_dirs,
                   "RUN_DIR [RUN_DIR2]: run directories (a running run's final path is enough: "
                   "its .partial-<pid> is found)")
      ->required()
      ->expected(1, 2);
  view->add_option("--port", o.port, "TCP port on 127.0.0.1 (default 0: any free port)")
      ->check(CLI::Range(0, 65535));
  view->add_option("--for", o.for_s, "Stop after this many seconds (default: until Ctrl-C)")
      ->check(CLI::NonNegativeNumber);
  return view;
}

int run_view_command(const ViewOptions& o) {
  const StopSignals stop;
  std::vector<std::shared_ptr<view::RunSource>> runs;
  for (const std::string& dir : o.run_dirs) {
    auto source = std::make_shared<view::RunSource>(dir);
    if (source->directory().empty()) {
      throw std::invalid_argument(dir + ": no such run directory (nor a running " + dir +
                                  ".partial-<pid>)");
    }
    runs.push_back(source);
  }
  view::ViewServer server(runs, o.port);
  std::printf("view: %s (Ctrl-C to stop)\n", server.url().c_str());
  std::fflush(stdout);
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(o.for_s);
  while (!stop.requested() && (o.for_s <= 0 || std::chrono::steady_clock::now() < until)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  server.stop();
  return 0;
}

CLI::App* add_report_run_command(CLI::App& app, ViewOptions& o) {
  CLI::App* report = app.add_subcommand(
      "report-run",
      "Write RUN_DIR/report.html: the run's summary, scores and figures in one file that opens "
      "with no server (docs/VIEW.md)");
  report->add_option("run_dir", o.report_dir, "A run directory")->required();
  report->add_option("--out", o.report_out, "File to write (default RUN_DIR/report.html)");
  return report;
}

int run_report_run_command(const ViewOptions& o) {
  if (!std::filesystem::is_directory(o.report_dir)) {
    throw std::invalid_argument(o.report_dir + ": no such run directory");
  }
  std::string path;
  try {
    path = view::write_report(o.report_dir, o.report_out);
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(e.what());
  }
  std::printf("wrote %s (%ju bytes)\n", path.c_str(),
              static_cast<std::uintmax_t>(std::filesystem::file_size(path)));
  return 0;
}

}  // namespace fdisim::cli
