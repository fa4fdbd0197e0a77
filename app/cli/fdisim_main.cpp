// SPDX-License-Identifier: MIT
// fdisim: run a scenario in one process, or benchmark it.
// Exit codes: 0 success, 1 the run failed, 2 bad input (command line, scenario, aircraft).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>
#include <CLI/CLI.hpp>

#include "app/cli/bench_modes.h"
#include "app/cli/campaign_command.h"
#include "app/cli/ctl_command.h"
#include "app/cli/describe_command.h"
#include "app/cli/mrac_design_command.h"
#include "app/cli/mrac_plot_command.h"
#include "app/cli/plot_command.h"
#include "app/cli/progress.h"
#include "app/cli/sfdi_tune_command.h"
#include "app/cli/stop_signals.h"
#include "app/cli/view_command.h"
#include "app/run/output_estimate.h"
#include "app/run/run_directory.h"
#include "app/run/run_files.h"
#include "app/run/simulation.h"
#include "app/version.h"
#include "app/view/live_viewer.h"
#include "app/view/run_report.h"
#include "config/config_error.h"
#include "config/scenario.h"
#include "dds/component_process.h"
#include "dds/coordinator/coordinator.h"
#include "dds/launch/launch.h"
#include "runtime/in_process_runner.h"
#include "runtime/run_fingerprint.h"

namespace {

using namespace fdisim;

constexpr int kExitFailed = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitInterrupted = 130;

/// Input problems the user must fix (as opposed to a failure of the run itself).
struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

config::Scenario load(const std::string& path) {
  try {
    return config::load_scenario(path);
  } catch (const config::ConfigError& e) {
    throw BadInput(e.what());
  }
}

/// The default scenario: the installed copy (PREFIX/share/fdisim/scenarios, next to PREFIX/bin)
/// when this executable is installed, else the source tree's.
std::string default_scenario_path() {
  const std::string file = "straight-and-level.yaml";
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::filesystem::path installed =
        exe.parent_path().parent_path() / "share" / "fdisim" / "scenarios" / file;
    if (std::filesystem::exists(installed, ec)) return installed.string();
  }
  return std::string(FDISIM_SOURCE_DIR) + "/deploy/scenarios/" + file;
}

/// report.html into the run directory before it is committed (docs/VIEW.md); a run without
/// the page installed says so and goes on.
void write_report(const std::string& staging, bool quiet) {
  const std::string why = view::write_report_of_run(staging);
  if (!why.empty() && !quiet) std::fprintf(stderr, "fdisim: no report.html: %s\n", why.c_str());
}

/// --view of `fdisim run` (docs/VIEW.md): port -1 is no viewer.
struct RunView {
  int port = -1;
  double linger_s = 2;
};

int run_command(const std::string& scenario_path, std::string out, bool force, bool quiet,
                bool plots, bool allow_large, const RunView& view) {
  // Ctrl-C or SIGTERM ends the run at the next check (every 2000 steps): the directory is kept
  // with what was recorded and verdict `interrupted` (issue 24), never left as .partial-PID.
  // Noted from here on, so that no signal finds a staging folder without its handler.
  const cli::StopSignals stop;
  const config::Scenario scenario = load(scenario_path);
  if (out.empty()) out = run::default_run_path(scenario.name);
  try {
    run::refuse_large_output(scenario, allow_large);
  } catch (const std::invalid_argument& e) {
    throw BadInput(e.what());
  }

  std::unique_ptr<run::RunDirectory> dir;
  try {
    dir = std::make_unique<run::RunDirectory>(out, force);
  } catch (const std::runtime_error& e) {
    throw BadInput(e.what());
  }
  std::unique_ptr<view::LiveViewer> viewer;
  if (view.port >= 0) {
    try {
      viewer = std::make_unique<view::LiveViewer>(scenario, out, dir->staging(), "run", view.port);
    } catch (const std::runtime_error& e) {
      throw BadInput(e.what());
    }
    std::printf("view: %s\n", viewer->url().c_str());
    std::fflush(stdout);
  }
  cli::Progress progress("run " + scenario.name, quiet);
  RunOptions options;
  options.record_dir = dir->staging();
  options.progress = [&](std::int64_t done, std::int64_t total) {
    progress.update(done, total);
    if (viewer) viewer->progress(done - 1);
  };

  options.stop_requested = [&stop] { return stop.requested(); };

  RunResult result;
  try {
    result = run_in_process(scenario, options);
  } catch (const runtime::WiringError& e) {
    throw BadInput(scenario_path + ": " + e.what());
  } catch (const config::ConfigError& e) {
    throw BadInput(e.what());  // e.g. an external diagnoser, which needs fdisim launch
  } catch (const RunEndedEarly& e) {
    run::write_resolved_scenario(dir->staging(), scenario);
    run::write_ended_early_summary(
        dir->staging(), scenario,
        {"run", e.interrupted() ? "interrupted" : "failed",
         e.interrupted() ? std::string(e.what()) + " (signal " + std::to_string(stop.signal()) + ")"
                         : e.what(),
         e.component(), e.last_complete_step()});
    write_report(dir->staging(), quiet);
    dir->commit();
    if (viewer) viewer->finished(false, view.linger_s);
    std::fprintf(stderr, "fdisim: run %s: %s\nfdisim: run directory kept: %s\n",
                 e.interrupted() ? "interrupted" : "failed", e.what(), out.c_str());
    return e.interrupted() ? kExitInterrupted : kExitFailed;
  }
  run::write_resolved_scenario(dir->staging(), scenario);
  run::write_manifest(dir->staging(), scenario, result);
  run::write_diagnoser_changes(dir->staging(), scenario, result.diagnoser_changes);
  run::write_summary(dir->staging(), scenario, result);
  write_report(dir->staging(), quiet);
  dir->commit();
  if (viewer) viewer->finished(true, view.linger_s);
  if (plots) cli::run_plot_command(out, quiet);

  if (!quiet) {
    const double sim_s = static_cast<double>(result.steps * result.dt_ns) * 1e-9;
    std::printf("run directory: %s\n", out.c_str());
    std::printf("steps %lld, sim %.3f s, wall %.3f s (%.0fx real time), fingerprint %s\n",
                static_cast<long long>(result.steps), sim_s, result.wall_time_s,
                result.wall_time_s > 0 ? sim_s / result.wall_time_s : 0.0,
                runtime::to_hex(result.fingerprint).c_str());
    if (result.has_metrics) {
      const auto& f = result.metrics;
      std::printf(
          "after %.0f s: max |altitude error| %.2f m, max |airspeed error| %.2f m/s, "
          "max |bank| %.2f deg\n",
          static_cast<double>(f.transient_ns) * 1e-9, f.max_abs_altitude_error_m,
          f.max_abs_airspeed_error_mps, f.max_abs_bank_rad * 180.0 / M_PI);
    }
  }
  return 0;
}

/// Steps per second of the scenario in one process: median and best of `repeat` runs, for
/// the flight alone (plant, sensors, autopilot), with the recorder's metrics, and recording CSVs.
int bench_command(const std::string& scenario_path, int repeat) {
  const config::Scenario scenario = load(scenario_path);
  const double sim_s = static_cast<double>(scenario.steps() * scenario.dt_ns) * 1e-9;
  std::printf("scenario %s (%s): %lld steps of %.3f ms (%.0f Hz), %.1f s simulated, %d runs each\n",
              scenario.name.c_str(), scenario_path.c_str(),
              static_cast<long long>(scenario.steps()), static_cast<double>(scenario.dt_ns) * 1e-6,
              1e9 / static_cast<double>(scenario.dt_ns), sim_s, repeat);
  const std::string tmp =
      (std::filesystem::temp_directory_path() / ("fdisim-bench-" + std::to_string(::getpid())))
          .string();
  struct Mode {
    const char* label;
    bool recorder;
    bool files;
  };
  const Mode modes[] = {{"plant+sensors+autopilot", false, false},
                        {"  + recorder (metrics only)", true, false},
                        {"  + recorder writing CSV", true, true}};
  std::uint64_t fingerprint = 0;
  for (const Mode& mode : modes) {
    std::vector<double> walls;
    for (int i = 0; i < repeat; ++i) {
      RunOptions options;
      options.with_sinks = mode.recorder;
      if (mode.files) {
        std::filesystem::remove_all(tmp);
        std::filesystem::create_directories(tmp);
        options.record_dir = tmp;
      }
      const RunResult r = run_in_process(scenario, options);
      walls.push_back(r.wall_time_s);
      if (fingerprint == 0) fingerprint = r.fingerprint;
      if (r.fingerprint != fingerprint) {
        std::fprintf(stderr, "bench: fingerprint changed between runs (%s != %s)\n",
                     runtime::to_hex(r.fingerprint).c_str(), runtime::to_hex(fingerprint).c_str());
        return kExitFailed;
      }
    }
    std::sort(walls.begin(), walls.end());
    const double median = walls[walls.size() / 2];
    const double best = walls.front();
    const double steps = static_cast<double>(scenario.steps());
    std::printf("%-30s median %9.0f steps/s (%6.0fx real time)   best %9.0f steps/s (%6.0fx)\n",
                mode.label, steps / median, sim_s / median, steps / best, sim_s / best);
  }
  std::filesystem::remove_all(tmp);
  std::printf("fingerprint %s (identical in every run)\n", runtime::to_hex(fingerprint).c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // The multi-process commands parse their own options (components/launch, dds, coordinator).
  if (argc >= 2 && std::string(argv[1]) == "launch") return launch::run_process(argc - 1, argv + 1);
  if (argc >= 2 && std::string(argv[1]) == "coordinator") {
    return coordinator::run_process(argc - 1, argv + 1);
  }
  if (argc >= 3 && std::string(argv[1]) == "component" && argv[2][0] != '-') {
    return fdisim::dds::run_component_process(argv[2], argc - 2, argv + 2);
  }
  CLI::App app{"fdisim: fault detection and isolation lab for small unmanned aircraft"};
  app.set_version_flag("--version", std::string("fdisim ") + kVersion + " (" + kGitCommit + ")");
  app.require_subcommand(1);

  std::string scenario_path;
  std::string out;
  bool force = false;
  bool quiet = false;
  bool allow_large = false;
  CLI::App* run = app.add_subcommand("run", "Run a scenario with every component in this process");
  run->add_option("scenario", scenario_path,
                  "Scenario file (YAML), e.g. deploy/scenarios/straight-and-level.yaml")
      ->required();
  run->add_option("--out", out, "Run directory to write (default: runs/<scenario>-<UTC time>)");
  run->add_flag("--force", force, "Replace the run directory if it exists");
  run->add_flag("--allow-large", allow_large,
                "Write the run even when it is estimated above 2 GiB of files");
  run->add_flag("-q,--quiet", quiet, "No progress and no result lines");
  bool plots = false;
  run->add_flag("--plots", plots,
                "Also draw the standard figures into RUN_DIR/plots (as `fdisim plot`)");

  bool view_flag = false;
  RunView run_view;
  run->add_flag("--view", view_flag,
                "Serve the live web view of this run on 127.0.0.1 while it runs (docs/VIEW.md)");
  run->add_option("--view-port", run_view.port, "Port of --view (default 0: any free port)")
      ->check(CLI::Range(0, 65535));
  run->add_option("--view-linger", run_view.linger_s,
                  "Seconds the view stays up after the run (default 2)")
      ->check(CLI::Range(0.0, 3600.0));

  std::string plot_dir;
  CLI::App* plot = cli::add_plot_command(app, plot_dir);
  cli::ViewOptions view_options;
  CLI::App* view = cli::add_view_command(app, view_options);
  CLI::App* report_run = cli::add_report_run_command(app, view_options);

  std::string bench_scenario;  // empty: default_scenario_path(), looked up only for bench
  int repeat = 0;              // 0: the mode's default, 5 runs in one process, 3 with --modes
  CLI::App* bench = app.add_subcommand(
      "bench", "Print steps per second and real-time factor of a scenario in one process");
  bench->add_option("scenario", bench_scenario, "Scenario file (default: the default scenario)");
  bench->add_option("--repeat", repeat, "Runs per mode (default 5; 3 with --modes)")
      ->check(CLI::Range(1, 1000));
  cli::add_mrac_design_command(app);
  cli::add_mrac_plot_command(app);
  cli::add_sfdi_tune_command(app);
  cli::CampaignOptions campaign_options;
  CLI::App* campaign = cli::add_campaign_command(app, campaign_options);
  CLI::App* report = cli::add_report_command(app, campaign_options);
  cli::CtlOptions ctl_options;
  CLI::App* ctl = cli::add_ctl_command(app, ctl_options);
  cli::DescribeOptions describe_options;
  CLI::App* describe = cli::add_describe_command(app, describe_options);
  bool modes = false;
  int window = 256;
  bench->add_flag("--modes", modes,
                  "Compare one process, launched over shared memory and over UDP, and a pipe");
  bench->add_option("--window", window, "Grant window of the launched runs [steps]")
      ->check(CLI::Range(1, 512));
  // Listed for --help; dispatched above.
  app.add_subcommand(
         "launch", "Run a scenario as one process per component over Fast DDS (see launch --help)")
      ->allow_extras();
  app.add_subcommand(
         "component",
         "Run one component NAME of a launched run (component NAME SCENARIO --domain D)")
      ->allow_extras();
  app.add_subcommand("coordinator",
                     "Run the coordinator of a launched run (see coordinator --help)")
      ->allow_extras();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kExitBadInput;
  }

  try {
    if (*run) {
      if (!view_flag) {
        run_view.port = -1;
      } else if (run_view.port < 0) {
        run_view.port = 0;
      }
      return run_command(scenario_path, out, force, quiet, plots, allow_large, run_view);
    }
    if (*view) return cli::run_view_command(view_options);
    if (*report_run) return cli::run_report_run_command(view_options);
    if (*plot) return cli::run_plot_command(plot_dir, false);
    if (*bench && bench_scenario.empty()) bench_scenario = default_scenario_path();
    if (*bench && modes) return cli::bench_modes(bench_scenario, repeat > 0 ? repeat : 3, window);
    if (*bench) return bench_command(bench_scenario, repeat > 0 ? repeat : 5);
    if (*campaign) return cli::run_campaign_command(campaign_options);
    if (*report) return cli::run_report_command(campaign_options);
    if (*ctl) return cli::run_ctl_command(ctl_options);
    if (*describe) return cli::run_describe_command(describe_options);
  } catch (const config::ConfigError& e) {
    std::fprintf(stderr, "fdisim: %s\n", e.what());
    return kExitBadInput;
  } catch (const BadInput& e) {
    std::fprintf(stderr, "fdisim: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "fdisim: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fdisim: run failed: %s\n", e.what());
    return kExitFailed;
  }
  return kExitFailed;
}
