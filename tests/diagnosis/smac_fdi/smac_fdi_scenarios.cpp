// SPDX-License-Identifier: MIT
// Tool, not a test: runs a smac-fdi scenario through the harness for some seeds, optionally
// with the diagnosers' params replaced, and prints the project scorer's numbers (each diagnoser).
//   smac_fdi_scenarios STEM [first_seed] [seeds] ['{params yaml}']
// e.g. smac_fdi_scenarios smac-fdi-wind 1 5 '{experimental: {adaptive_threshold_gain: 2.5}}'
#include <cstdio>
#include <cstdlib>
#include <string>

#include "config/scenario.h"
#include "smac_scenario_run.h"

using namespace fdisim;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s STEM [first_seed] [seeds] ['{params}']\n", argv[0]);
    return 2;
  }
  const std::string stem = argv[1];
  const std::uint64_t first = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 1;
  const std::uint64_t count = argc > 3 ? std::strtoull(argv[3], nullptr, 10) : 1;
  config::Scenario s = config::load_scenario(testing::smac_scenario_path(stem));
  if (argc > 4) {
    for (auto& d : s.diagnosers) d.params_yaml = argv[4];
  }
  for (std::uint64_t seed = first; seed < first + count; ++seed) {
    harness::Overrides o;
    o.seed = seed;
    o.record = false;
    const harness::Result r = harness::run(s, o);
    for (const auto& d : r.run.diagnosers) {
      testing::print_scores(stem + " seed " + std::to_string(seed) + " " + d.name, d.scorer);
    }
  }
  return 0;
}
