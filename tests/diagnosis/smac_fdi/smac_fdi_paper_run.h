// SPDX-License-Identifier: MIT
#pragma once

// Runs a SmacLoop for a duration and evaluates it (shared by the e2e test and the tools).

#include <cstdio>
#include <string>
#include <vector>

#include "fdi_metrics.h"
#include "smac_loop.h"

namespace fdisim::testing {

struct PaperRun {
  std::vector<FdiSample> samples;
  RunResult result;
  double max_abs_bank_rad = 0.0;
};

inline std::vector<FaultWindow> windows_of(const std::vector<plant::SurfaceFault>& faults,
                                           std::int64_t dt_ns) {
  std::vector<FaultWindow> w;
  for (const plant::SurfaceFault& f : faults) {
    w.push_back({f.surface, static_cast<double>(f.start_step * dt_ns) * 1e-9,
                 static_cast<double>(f.end_step * dt_ns) * 1e-9});
  }
  return w;
}

/// `csv`, when given, receives every diagnoser sample: t, truth mask, then SmacFdi::signal_names().
inline PaperRun run_smac(const SmacLoopSetup& setup, double duration_s, std::FILE* csv = nullptr) {
  PaperRun run;
  SmacLoop loop(setup);
  if (csv != nullptr) {
    std::fprintf(csv, "t_s,truth_mask");
    for (const std::string& n : loop.fdi().signal_names()) std::fprintf(csv, ",%s", n.c_str());
    for (const auto& s : loop.aircraft().surfaces) std::fprintf(csv, ",cmd_%s_rad", s.name.c_str());
    std::fprintf(csv, "\n");
  }
  const auto steps = static_cast<std::int64_t>(std::llround(duration_s * 1e9)) / setup.dt_ns;
  for (std::int64_t i = 0; i < steps; ++i) {
    loop.step();
    run.max_abs_bank_rad = std::max(run.max_abs_bank_rad, std::abs(loop.truth().euler_rad.x()));
    if (!loop.fdi_stepped()) continue;
    const auto& o = loop.fdi_out();
    if (csv != nullptr) {
      std::fprintf(csv, "%.2f,%u", loop.t_s(), loop.truth().stuck_mask);
      for (double v : loop.fdi().signal_values(o)) std::fprintf(csv, ",%.6g", v);
      for (int i = 0; i < loop.command().command_rad.size(); ++i)
        std::fprintf(csv, ",%.6g", loop.command().command_rad[i]);
      std::fprintf(csv, "\n");
    }
    run.samples.push_back({loop.t_s(), loop.truth().stuck_mask, o.fault_detected,
                           o.isolated_surface});
  }
  run.result = evaluate(run.samples, windows_of(setup.faults, setup.dt_ns));
  return run;
}

inline void print_result(const PaperRun& run, const plant::AircraftParams& aircraft) {
  auto opt = [](const std::optional<double>& v) { return v ? *v : -1.0; };
  for (const FaultResult& f : run.result.faults) {
    std::printf("  %-9s [%5.0f, %5.0f) s: detection %6.2f s, isolation %6.2f s as %-9s, "
                "removal %6.2f s\n",
                aircraft.surfaces[static_cast<std::size_t>(f.fault.surface)].name.c_str(),
                f.fault.start_s, f.fault.end_s, opt(f.detection_delay_s), opt(f.isolation_delay_s),
                f.isolated_as >= 0
                    ? aircraft.surfaces[static_cast<std::size_t>(f.isolated_as)].name.c_str()
                    : "none",
                opt(f.removal_delay_s));
  }
  std::printf("  false alarms: %zu", run.result.false_alarm_times_s.size());
  for (double t : run.result.false_alarm_times_s) std::printf(" %.2f", t);
  std::printf(" s; max |bank| %.2f deg\n", run.max_abs_bank_rad / kDeg);
}

}  // namespace fdisim::testing
