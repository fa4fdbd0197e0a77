// SPDX-License-Identifier: MIT
// Prints the SMAC-FDI Sec. 4 scenario's delays and false alarms, and a fault-free run's.
//   build/tests/diagnosis/smac_fdi/smac_fdi_paper_scenario [seeds]
#include <cstdio>
#include <cstdlib>

#include "smac_fdi_paper_run.h"

int main(int argc, char** argv) {
  using namespace fdisim::testing;
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 1;
  std::FILE* csv = argc > 2 ? std::fopen(argv[2], "w") : nullptr;  // paper run of seed 1
  std::FILE* csv_free = argc > 3 ? std::fopen(argv[3], "w") : nullptr;
  for (int seed = 1; seed <= seeds; ++seed) {
    SmacLoopSetup setup;
    setup.seed = static_cast<std::uint64_t>(seed);
    setup.faults = paper_faults();
    std::printf("Paper scenario (Sec. 4), seed %d:\n", seed);
    print_result(run_smac(setup, 300.0, seed == 1 ? csv : nullptr), smac_aircraft());
    setup.faults.clear();
    std::printf("Fault-free 300 s, seed %d:\n", seed);
    print_result(run_smac(setup, 300.0, seed == 1 ? csv_free : nullptr), smac_aircraft());
  }
  if (csv != nullptr) std::fclose(csv);
  if (csv_free != nullptr) std::fclose(csv_free);
  return 0;
}
