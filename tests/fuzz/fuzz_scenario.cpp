// SPDX-License-Identifier: MIT
// libFuzzer target: scenario text -> resolved scenario (config::load_scenario_text), as if the
// text were a file in deploy/scenarios/ (relative aircraft paths and `base:` chains resolve
// against deploy's files), then written back (config::to_yaml) and read again: a scenario that
// was accepted must round-trip.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "config/scenario.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string source = fdisim::fuzz::scratch_dir() + "/scenarios/fuzz-input.yaml";
  fdisim::fuzz::expect_clear_error([&] {
    const fdisim::config::Scenario scenario = fdisim::config::load_scenario_text(text, source);
    const std::string resolved = fdisim::config::to_yaml(scenario);
    std::string again;
    try {
      again = fdisim::config::to_yaml(fdisim::config::load_scenario_text(resolved, source));
    } catch (const std::exception& e) {
      std::fprintf(stderr, "fuzz: an accepted scenario does not read back: %s\n%s\n", e.what(),
                   resolved.c_str());
      std::abort();
    }
    if (again != resolved) {
      std::fprintf(stderr, "fuzz: to_yaml does not round-trip:\n%s\n---\n%s\n", resolved.c_str(),
                   again.c_str());
      std::abort();
    }
  });
  return 0;
}
