// SPDX-License-Identifier: MIT
// libFuzzer target: an aircraft file's bytes -> config::load_aircraft (from a file, as fdisim
// reads it).
#include <cstddef>
#include <cstdint>

#include "config/scenario.h"
#include "model/aircraft_params.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = fdisim::fuzz::write_scratch("aircraft-input.yaml", data, size);
  fdisim::fuzz::expect_clear_error([&] { (void)fdisim::config::load_aircraft(path); });
  return 0;
}
