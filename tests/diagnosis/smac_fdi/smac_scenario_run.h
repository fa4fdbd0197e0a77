// SPDX-License-Identifier: MIT
#pragma once

// Runs a smac-fdi-* scenario (deploy/scenarios/smac-fdi-paper.yaml, tests/papers/smac-fdi/)
// through the harness and prints the project scorer's numbers for its diagnoser `smac` (shared
// by the e2e tests and smac_fdi_scenarios).

#include <cstdio>
#include <string>

#include "app/harness/harness.h"
#include "tests/support/scenario_files.h"

namespace fdisim::testing {

inline std::string smac_scenario_path(const std::string& stem) { return scenario_file(stem); }

/// The scores of the diagnoser named `name`; throws if there is none.
inline const record::FdiScorer& scorer_of(const harness::Result& r,
                                          const std::string& name = "smac") {
  for (const auto& d : r.run.diagnosers) {
    if (d.name == name) return d.scorer;
  }
  throw std::runtime_error("no diagnoser " + name);
}

inline void print_scores(const std::string& title, const record::FdiScorer& s) {
  auto sec = [](const std::optional<std::int64_t>& ns) {
    return ns ? static_cast<double>(*ns) * 1e-9 : -1.0;
  };
  std::printf("%s\n", title.c_str());
  for (std::size_t i = 0; i < s.scores().size(); ++i) {
    const record::ScoredFault& f = s.faults()[i];
    const record::FaultScore& c = s.scores()[i];
    std::printf("  %-10s detection %6.2f s  isolation %6.2f s as %-10s removal %6.2f s\n",
                f.target.c_str(), sec(c.detection_delay_ns), sec(c.isolation_delay_ns),
                c.isolated_as.empty() ? "none" : c.isolated_as.c_str(), sec(c.removal_delay_ns));
  }
  std::printf("  false alarms: %zu", s.false_alarm_times_ns().size());
  for (auto t : s.false_alarm_times_ns()) std::printf(" %.2f", static_cast<double>(t) * 1e-9);
  std::printf(" s\n");
}

}  // namespace fdisim::testing
