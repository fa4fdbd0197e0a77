// SPDX-License-Identifier: MIT
#include "app/cli/bench_modes.h"

#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/run/simulation.h"
#include "components/block_params.h"
#include "config/scenario.h"
#include "dds/launch/launch.h"
#include "dds/wiring.h"
#include "fdisim_msgs.h"
#include "runtime/run_fingerprint.h"

namespace fdisim::cli {
namespace {

using Clock = std::chrono::steady_clock;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

/// Median round trip [s] of `bytes` between two processes over a pair of pipes.
double pipe_round_trip_s(std::size_t bytes, int batches, int per_batch) {
  int ping[2], pong[2];
  if (::pipe(ping) != 0 || ::pipe(pong) != 0) return 0;
  std::vector<char> buf(bytes, 'x');
  auto read_all = [](int fd, char* p, std::size_t n) {
    while (n > 0) {
      const ssize_t r = ::read(fd, p, n);
      if (r <= 0) return false;
      p += r;
      n -= static_cast<std::size_t>(r);
    }
    return true;
  };
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(ping[1]);
    ::close(pong[0]);
    while (read_all(ping[0], buf.data(), bytes)) {
      if (::write(pong[1], buf.data(), bytes) != static_cast<ssize_t>(bytes)) break;
    }
    ::_exit(0);
  }
  ::close(ping[0]);
  ::close(pong[1]);
  std::vector<double> per_trip;
  for (int b = 0; b < batches; ++b) {
    const auto t0 = Clock::now();
    for (int i = 0; i < per_batch; ++i) {
      if (::write(ping[1], buf.data(), bytes) != static_cast<ssize_t>(bytes)) break;
      read_all(pong[0], buf.data(), bytes);
    }
    per_trip.push_back(std::chrono::duration<double>(Clock::now() - t0).count() / per_batch);
  }
  ::close(ping[1]);
  ::close(pong[0]);
  ::waitpid(pid, nullptr, 0);
  return median(per_trip);
}

struct Launched {
  double wall_s = 0;
  double total_s = 0;  ///< from the coordinator's start to its summary: join + steps + end
  std::string fingerprint;
  std::map<std::string, long> rss_kb;
  std::map<std::string, double> cpu_s;
  std::map<std::string, long> switches;
  int code = 1;
};

Launched launch_once(const std::string& scenario, dds::Transport t, bool secure, int window,
                     const std::string& out) {
  launch::Options o;
  o.scenario_path = scenario;
  o.out = out;
  o.force = true;
  o.quiet = true;
  o.transport = t;
  o.window = window;
  o.secure = secure;
  if (secure) o.join_timeout_s = 60;  // as `fdisim launch --secure` (docs/SECURITY.md)
  Launched l;
  const launch::Result r = launch::run(o);
  l.code = r.exit_code;
  l.rss_kb = r.max_rss_kb;
  l.cpu_s = r.cpu_s;
  l.switches = r.context_switches;
  std::ifstream in(out + "/summary.json");
  if (in) {
    const auto j = nlohmann::json::parse(in, nullptr, false);
    if (!j.is_discarded()) {
      l.wall_s = j.value("wall_time_s", 0.0);
      l.total_s = j.value("total_time_s", 0.0);
      l.fingerprint = j.value("fingerprint", std::string());
    }
  }
  std::filesystem::remove_all(out);
  return l;
}

}  // namespace

int bench_modes(const std::string& scenario_path, int repeat, int window) {
  const config::Scenario s = config::load_scenario(scenario_path);
  const double steps = static_cast<double>(s.steps());
  const double sim_s = steps * static_cast<double>(s.dt_ns) * 1e-9;
  const dds::Wiring w = dds::wiring_of(s);
  const std::string tmp = (std::filesystem::temp_directory_path() /
                           ("fdisim-bench-modes-" + std::to_string(::getpid())))
                              .string();
  std::filesystem::create_directories(tmp);
  std::printf("scenario %s: %lld steps at %.0f Hz (%.1f s simulated); members:", s.name.c_str(),
              static_cast<long long>(s.steps()), 1e9 / static_cast<double>(s.dt_ns), sim_s);
  for (const auto& m : w.members) std::printf(" %s/%d", m.c_str(), w.dividers.at(m));
  std::printf(" (name/divider); window %d; %d run(s) per mode\n", window, repeat);

  // Hops on the critical path per base step: the feedback loop plant -> sensors -> autopilot
  // -> plant has three edges and repeats every max(divider) steps of its slowest member.
  double loop_hops = 0;
  if (w.dividers.count("sensors") && w.dividers.count("autopilot")) {
    const int d =
        std::max({w.dividers.at("plant"), w.dividers.at("sensors"), w.dividers.at("autopilot")});
    loop_hops = 3.0 / d;
  }

  std::vector<double> walls;
  std::uint64_t fp = 0;
  for (int i = 0; i < repeat; ++i) {
    RunOptions ro;
    ro.record_dir = tmp + "/inproc";
    std::filesystem::create_directories(ro.record_dir);
    const RunResult r = run_in_process(s, ro);
    walls.push_back(r.wall_time_s);
    fp = r.fingerprint;
  }
  const double inproc_step_s = median(walls) / steps;
  std::printf("%-36s %9.0f steps/s %7.0fx real time  fingerprint %s\n",
              "one process, in-process bus", 1 / inproc_step_s, sim_s / median(walls),
              runtime::to_hex(fp).c_str());

  const std::size_t payload = msg::AircraftState::getMaxCdrSerializedSize();
  const double rtt = pipe_round_trip_s(payload, 10, 2000);
  std::printf("%-36s %9.1f us round trip, %.1f us per hop (%zu-byte payload)\n",
              "raw floor: pipe between 2 processes", rtt * 1e6, rtt * 0.5e6, payload);

  int result = 0;
  // The --secure rows give the cost of DDS-Security (docs/SECURITY.md) beside the others.
  struct Mode {
    const char* label;
    dds::Transport transport;
    bool secure;
  };
  const Mode modes[] = {{"launched, shared memory", dds::Transport::shm, false},
                        {"launched, shared memory, --secure", dds::Transport::shm, true},
                        {"launched, UDP on 127.0.0.1", dds::Transport::udp, false},
                        {"launched, UDP, --secure", dds::Transport::udp, true}};
  for (const auto& [label, transport, secure] : modes) {
    std::vector<double> lw, overhead;
    std::map<std::string, long> rss;
    std::map<std::string, std::vector<double>> cpu, switches;
    std::string lfp;
    for (int i = 0; i < repeat; ++i) {
      const Launched l = launch_once(scenario_path, transport, secure, window, tmp + "/launch");
      if (l.code != 0) {
        std::printf("%-36s failed (exit %d)\n", label, l.code);
        result = 1;
        break;
      }
      lw.push_back(l.wall_s);
      overhead.push_back(l.total_s - l.wall_s);
      lfp = l.fingerprint;
      for (const auto& [n, kb] : l.rss_kb) rss[n] = std::max(rss[n], kb);
      for (const auto& [n, c] : l.cpu_s) cpu[n].push_back(c);
      for (const auto& [n, c] : l.switches) switches[n].push_back(static_cast<double>(c));
    }
    if (lw.empty()) continue;
    const double step_s = median(lw) / steps;
    std::printf("%-36s %9.0f steps/s %7.1fx real time  fingerprint %s%s\n", label, 1 / step_s,
                sim_s / median(lw), lfp.c_str(),
                lfp == runtime::to_hex(fp) ? " (same)" : " (DIFFERENT)");
    if (lfp != runtime::to_hex(fp)) result = 1;
    std::printf("  join and end (coordinator's total minus stepping time): %.2f s\n",
                median(overhead));
    if (loop_hops > 0) {
      const double hop_s = (step_s - inproc_step_s) / loop_hops;
      std::printf(
          "  %.2f hops per step on the critical path: %.1f us per hop = %.2fx the raw floor\n",
          loop_hops, hop_s * 1e6, hop_s / (rtt * 0.5));
    }
    // CPU per step (median over the repeats): on 2 cores the processes share, the sum bounds
    // the speed whatever the latency of a hop.
    double cpu_total = 0;
    std::printf("  CPU per step [us]:");
    for (const auto& [n, c] : cpu) {
      const double us = median(c) / steps * 1e6;
      cpu_total += us;
      std::printf(" %s %.1f", n.c_str(), us);
    }
    std::printf(" (sum %.1f: %.2f of the wall time per step)\n", cpu_total,
                cpu_total * 1e-6 / step_s);
    // A thread wake-up is the unit cost of a hop (the pipe floor pays one per hop).
    double switches_total = 0;
    std::printf("  context switches per step:");
    for (const auto& [n, c] : switches) {
      const double per_step = median(c) / steps;
      switches_total += per_step;
      std::printf(" %s %.2f", n.c_str(), per_step);
    }
    std::printf(" (sum %.1f, %.1f per critical-path hop)\n", switches_total,
                loop_hops > 0 ? switches_total / loop_hops : 0.0);
    std::printf("  peak RSS [MiB]:");
    for (const auto& [n, kb] : rss)
      std::printf(" %s %.1f", n.c_str(), static_cast<double>(kb) / 1024.0);
    std::printf("\n");
    std::fflush(stdout);
  }
  std::filesystem::remove_all(tmp);
  return result;
}

}  // namespace fdisim::cli
