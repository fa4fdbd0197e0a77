// SPDX-License-Identifier: MIT
// Tool, not a test: what a yaw loop does to the rudder fault of a smac-fdi scenario and what it
// costs (README, SMAC-FDI, "The yaw loop"). Runs the scenario through the harness with the
// autopilot gains replaced, and prints per seed:
//  - the rudder fault's command/position gap [deg], LP1(r~) [rad/s] and Gamma2 [rad/s] at
//    0.25 .. 2 s after its start, and the scorer's delays for every fault;
//  - handling over the rudder's window and over the run after 20 s: max |beta|, |bank|,
//    heading and altitude error, and the rudder's peak command in the window;
//  - with `fault-free`, the same scenario without faults for 600 s: false alarms, Gamma2 mean
//    and max after 5 s, the rudder command's standard deviation.
//   smac_fdi_yaw_probe STEM [first_seed] [seeds] ['{gains yaml}'] [faults|fault-free]
//       ['{diagnoser params}' (replaces every diagnoser's params)]
// e.g. smac_fdi_yaw_probe smac-fdi-paper-default-loop 1 5 '{k_lateral_accel: 0.02}'
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "config/autopilot_gains_file.h"
#include "config/scenario.h"
#include "numerics/units.h"
#include "smac_scenario_run.h"

using namespace fdisim;

namespace {

using fdisim::numerics::kRadToDeg;

std::size_t row_at(const std::vector<double>& t, double t_s) {
  const auto it = std::lower_bound(t.begin(), t.end(), t_s - 1e-9);
  return it == t.end() ? t.size() - 1 : static_cast<std::size_t>(it - t.begin());
}

struct Window {
  double max_beta_deg = 0.0, max_bank_deg = 0.0, max_heading_deg = 0.0, max_altitude_m = 0.0;
};

Window handling(const harness::Result& r, double from_s, double to_s) {
  const harness::Table& a = r.signals.at("aircraft_state");
  const auto t = a.column("t_s");
  const auto beta = a.column("beta_rad");
  const auto roll = a.column("roll_rad");
  const auto yaw = a.column("yaw_rad");
  const auto h = a.column("altitude_m");
  const auto& ref = r.scenario.autopilot.reference;
  Window w;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < from_s || t[i] >= to_s) continue;
    w.max_beta_deg = std::max(w.max_beta_deg, std::abs(beta[i]) * kRadToDeg);
    w.max_bank_deg = std::max(w.max_bank_deg, std::abs(roll[i]) * kRadToDeg);
    w.max_heading_deg =
        std::max(w.max_heading_deg,
                 std::abs(std::remainder(yaw[i] - ref.heading_rad, 2 * M_PI)) * kRadToDeg);
    w.max_altitude_m = std::max(w.max_altitude_m, std::abs(h[i] - ref.altitude_m));
  }
  return w;
}

void print_window(const char* name, const Window& w) {
  std::printf(
      "  %-8s max |beta| %5.2f deg  |bank| %5.2f deg  |heading err| %5.2f deg  |alt err| %5.2f m\n",
      name, w.max_beta_deg, w.max_bank_deg, w.max_heading_deg, w.max_altitude_m);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s STEM [first_seed] [seeds] ['{gains}'] [faults|fault-free]\n",
                 argv[0]);
    return 2;
  }
  const std::string stem = argv[1];
  const std::uint64_t first = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 1;
  const std::uint64_t count = argc > 3 ? std::strtoull(argv[3], nullptr, 10) : 1;
  const bool fault_free = argc > 5 && std::string(argv[5]) == "fault-free";
  config::Scenario s = config::load_scenario(testing::smac_scenario_path(stem));
  if (argc > 4 && std::string(argv[4]) != "{}") {
    const YAML::Node node = YAML::Load(argv[4]);
    config::MapReader gains = config::Value(node, node.Mark(), "argv", "gains").as_map();
    config::read_autopilot_gains(gains, s.autopilot.gains);
    s.autopilot.gains_given = true;
  }
  if (argc > 6) {
    for (auto& d : s.diagnosers) d.params_yaml = argv[6];
  }
  if (fault_free) {
    s.faults.clear();
    s.duration_ns = 600'000'000'000;
  }
  for (std::uint64_t seed = first; seed < first + count; ++seed) {
    harness::Overrides o;
    o.seed = seed;
    const harness::Result r = harness::run(s, o);
    const harness::Table& d = r.signals.at("diagnosis_smac");
    const auto td = d.column("t_s");
    const auto gamma2 = d.column("gamma2_radps");
    const auto lp1r = d.column("lp1_residual_r_radps");
    const harness::Table& c = r.signals.at("actuator_commands");
    const harness::Table& p = r.signals.at("surface_deflections");
    const auto tc = c.column("t_s");
    const auto cmd = c.column("rudder_cmd_rad");
    const auto tp = p.column("t_s");
    const auto pos = p.column("rudder_rad");
    const record::FdiScorer& sc = testing::scorer_of(r);
    const double end_s = static_cast<double>(r.scenario.duration_ns) * 1e-9;
    if (fault_free) {
      double sum = 0.0, max = 0.0;
      std::size_t n = 0;
      for (std::size_t i = 0; i < td.size(); ++i) {
        if (td[i] < 5.0) continue;
        sum += gamma2[i];
        max = std::max(max, gamma2[i]);
        ++n;
      }
      double m = 0.0, m2 = 0.0;
      std::size_t nc = 0;
      for (std::size_t i = 0; i < tc.size(); ++i) {
        if (tc[i] < 20.0) continue;
        m += cmd[i];
        m2 += cmd[i] * cmd[i];
        ++nc;
      }
      m /= static_cast<double>(nc);
      std::printf(
          "%s seed %llu fault-free 600 s: false alarms %zu  Gamma2 mean %.4f max %.4f  rudder cmd "
          "sd %.3f deg\n",
          stem.c_str(), static_cast<unsigned long long>(seed), sc.false_alarm_times_ns().size(),
          sum / static_cast<double>(n), max,
          std::sqrt(std::max(0.0, m2 / static_cast<double>(nc) - m * m)) * kRadToDeg);
      print_window("run", handling(r, 20.0, end_s));
      continue;
    }
    testing::print_scores(stem + " seed " + std::to_string(seed), sc);
    for (std::size_t i = 0; i < sc.faults().size(); ++i) {
      const record::ScoredFault& f = sc.faults()[i];
      if (f.target != "rudder") continue;
      const double t0 = static_cast<double>(f.start_ns) * 1e-9;
      const double t1 = static_cast<double>(f.end_ns) * 1e-9;
      std::printf("  rudder +dt:");
      for (double dt : {0.25, 0.5, 0.75, 1.0, 1.5, 2.0}) {
        const double gap = cmd[row_at(tc, t0 + dt)] - pos[row_at(tp, t0 + dt)];
        std::printf("  %.2f s: gap %5.2f deg r~ %+.4f G2 %.4f", dt, gap * kRadToDeg,
                    lp1r[row_at(td, t0 + dt)], gamma2[row_at(td, t0 + dt)]);
      }
      double peak = 0.0;
      for (std::size_t k = row_at(tc, t0); k < row_at(tc, t1); ++k)
        peak = std::max(peak, std::abs(cmd[k]));
      std::printf("\n  rudder peak |cmd| in window %.2f deg, cmd at release %.2f deg\n",
                  peak * kRadToDeg, cmd[row_at(tc, t1) - 1] * kRadToDeg);
      print_window("rudder", handling(r, t0, t1));
    }
    print_window("run", handling(r, 20.0, end_s));
  }
  return 0;
}
