// SPDX-License-Identifier: MIT
// Tool, not a test: the SMAC-FDI health tests of a scenario's loop on every surface in turn,
// healthy or with one surface stuck, through the harness (the framework's own timing).
// A smac-fdi scenario names a fault per surface at most once, so a healthy surface is rarely
// tested there; here the faults are replaced and Gamma2,thresh is set to 1e-6, so that
// ThereIsaFault is always up and the isolator cycles through every surface (Sec. 3.5).
// Prints per surface, over all seeds:
//  - healthy: tests, false declarations, Lambda/threshold at the test's start and its maximum
//    after settle_s (the margin a declaration needs), and when in the test that maximum falls;
//  - stuck (`stuck SURFACE ANGLE_DEG`, from 5 s): how long after its test began the stuck
//    surface was declared, and how many of its tests passed it (missed).
//   smac_fdi_forced_tests STEM [first_seed] [seeds] [duration_s] [healthy | stuck SURFACE
//   ANGLE_DEG]
//       ['{diagnoser params}' (replaces the `smac` diagnoser's params; gamma2 forced as above)]
// e.g. smac_fdi_forced_tests smac-fdi-paper 1 10 200 healthy
//      smac_fdi_forced_tests smac-fdi-paper 1 10 60 stuck rudder -1
// (a surface tested twice in a row counts as one test; after a declaration the surface stays
// excited, and declared until its Lambda falls below half its threshold for clear_s)
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "config/scenario.h"
#include "diagnosis/smac_fdi/fault_isolator.h"
#include "smac_scenario_run.h"

using namespace fdisim;

namespace {

struct SurfaceStats {
  int tests = 0, declared = 0, missed = 0;
  double start_ratio_max = 0.0, start_ratio_sum = 0.0;  // Lambda/threshold at the test's start
  double peak_ratio_max = 0.0, peak_ratio_sum = 0.0;    // max after settle
  double peak_at_sum = 0.0;                             // its time in the test [s]
  std::vector<double> declared_after_s;                 // stuck: from the test's start
};

std::string forced_params(const std::string& params_yaml) {
  YAML::Node p = YAML::Load(params_yaml);
  if (!p.IsMap()) p = YAML::Node(YAML::NodeType::Map);
  p["gamma2_threshold_radps"] = 1e-6;
  YAML::Emitter e;
  e << YAML::Flow << p;
  return e.c_str();
}

}  // namespace

int run(int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]) == "--help") {
    std::fprintf(stderr,
                 "usage: %s STEM [first_seed] [seeds] [duration_s] [healthy | stuck SURFACE "
                 "ANGLE_DEG] ['{params}']\n",
                 argv[0]);
    return 2;
  }
  const std::string stem = argv[1];
  const std::uint64_t first = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 1;
  const std::uint64_t count = argc > 3 ? std::strtoull(argv[3], nullptr, 10) : 1;
  const double duration_s = argc > 4 ? std::atof(argv[4]) : 200.0;
  int arg = 5;
  const bool stuck = argc > arg && std::string(argv[arg]) == "stuck";
  std::string stuck_surface;
  double stuck_deg = 0.0;
  if (stuck) {
    if (argc < arg + 3) {
      std::fprintf(stderr, "stuck needs SURFACE ANGLE_DEG\n");
      return 2;
    }
    stuck_surface = argv[arg + 1];
    stuck_deg = std::atof(argv[arg + 2]);
    arg += 3;
  } else if (argc > arg) {
    ++arg;  // "healthy"
  }
  config::Scenario s = config::load_scenario(testing::smac_scenario_path(stem));
  const auto smac = std::find_if(s.diagnosers.begin(), s.diagnosers.end(),
                                 [](const config::DiagnoserSpec& d) { return d.name == "smac"; });
  if (smac == s.diagnosers.end()) {
    std::fprintf(stderr, "%s has no diagnoser `smac`\n", stem.c_str());
    return 2;
  }
  smac->params_yaml = forced_params(argc > arg ? argv[arg] : smac->params_yaml);
  s.diagnosers = {*smac};
  s.diagnoser_changes.clear();
  s.active_diagnoser.clear();
  s.faults.clear();
  const int stuck_index = stuck ? s.aircraft.surface_index(stuck_surface) : -1;
  if (stuck) {
    if (stuck_index < 0) {
      std::fprintf(stderr, "no surface %s\n", stuck_surface.c_str());
      return 2;
    }
    config::FaultSpec f;
    f.surface = stuck_surface;
    f.surface_fault.angle_rad = stuck_deg * 3.14159265358979323846 / 180.0;
    f.start_ns = 5'000'000'000;
    s.faults.push_back(f);
  }
  const std::size_t n = s.aircraft.surfaces.size();
  std::vector<SurfaceStats> stats(n);
  // The isolator's default settle time: where a declaration can first happen (the tool reports
  // the peak after it; it does not decide).
  const double settle_s = diagnosis::smac_fdi::FaultIsolator::Params{}.settle_s;
  for (std::uint64_t seed = first; seed < first + count; ++seed) {
    harness::Overrides o;
    o.seed = seed;
    o.duration_s = duration_s;
    const harness::Result r = harness::run(s, o);
    const harness::Table& d = r.signals.at("diagnosis_smac");
    const auto t = d.column("t_s");
    const auto under = d.column("under_test");
    const auto isolated = d.column("isolated");
    std::vector<std::vector<double>> lambda(n), threshold(n);
    for (std::size_t i = 0; i < n; ++i) {
      const std::string& name = s.aircraft.surfaces[i].name;
      lambda[i] = d.column("lambda_" + name + "_rad");
      threshold[i] = d.column("lambda_threshold_" + name + "_rad");
    }
    // A test: a run of rows with under_test == i and nothing isolated, begun after 5 s (the
    // filters' start and, when stuck, the fault's); it ends in a declaration of i or not.
    std::size_t j = 0;
    while (j < t.size()) {
      const int u = static_cast<int>(under[j]);
      if (u < 0 || isolated[j] >= 0) {
        ++j;
        continue;
      }
      const auto i = static_cast<std::size_t>(u);
      const std::size_t begin = j;
      const auto in_test = [&](std::size_t row) {
        return static_cast<int>(under[row]) == u && isolated[row] < 0;
      };
      if (t[begin] < 5.0) {  // begun before the fault (or the filters' start): not counted
        while (j < t.size() && in_test(j)) ++j;
        continue;
      }
      double peak = 0.0, peak_at = 0.0;
      while (j < t.size() && in_test(j)) {
        const double ratio = lambda[i][j] / threshold[i][j];
        if (t[j] - t[begin] >= settle_s && ratio > peak) {
          peak = ratio;
          peak_at = t[j] - t[begin];
        }
        ++j;
      }
      if (j == t.size()) break;  // the run ended inside it
      const bool declared = static_cast<int>(isolated[j]) == u;
      SurfaceStats& st = stats[i];
      ++st.tests;
      const double start = lambda[i][begin] / threshold[i][begin];
      st.start_ratio_sum += start;
      st.start_ratio_max = std::max(st.start_ratio_max, start);
      st.peak_ratio_sum += peak;
      st.peak_ratio_max = std::max(st.peak_ratio_max, peak);
      st.peak_at_sum += peak_at;
      if (declared) {
        ++st.declared;
        st.declared_after_s.push_back(t[j] - t[begin]);
      } else if (u == stuck_index) {
        ++st.missed;
      }
      while (j < t.size() && isolated[j] >= 0) ++j;  // past the declaration and its clearing
    }
  }
  std::printf(
      "%s, %s, seeds %llu..%llu, %.0f s each (Gamma2,thresh 1e-6: every surface tested "
      "in turn)\n",
      stem.c_str(),
      stuck ? (stuck_surface + " stuck at " + std::to_string(stuck_deg) + " deg from 5 s").c_str()
            : "no fault",
      static_cast<unsigned long long>(first), static_cast<unsigned long long>(first + count - 1),
      duration_s);
  std::printf(
      "%-10s %5s %8s | Lambda/threshold: start mean  max | after settle: peak mean  max  "
      "at (mean) | declared after\n",
      "surface", "tests", "declared");
  for (std::size_t i = 0; i < n; ++i) {
    const SurfaceStats& st = stats[i];
    if (st.tests == 0) continue;
    const double k = static_cast<double>(st.tests);
    std::printf("%-10s %5d %8d | %21.3f %5.3f | %17.3f %5.3f %6.2f s |",
                s.aircraft.surfaces[i].name.c_str(), st.tests, st.declared, st.start_ratio_sum / k,
                st.start_ratio_max, st.peak_ratio_sum / k, st.peak_ratio_max, st.peak_at_sum / k);
    if (!st.declared_after_s.empty()) {
      const auto [lo, hi] =
          std::minmax_element(st.declared_after_s.begin(), st.declared_after_s.end());
      std::printf(" %.2f-%.2f s", *lo, *hi);
    }
    if (static_cast<int>(i) == stuck_index) std::printf(" (missed %d)", st.missed);
    std::printf("\n");
  }
  return 0;
}

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "smac_fdi_forced_tests: %s\n", e.what());
    return 1;
  }
}
