// SPDX-License-Identifier: MIT
// libFuzzer target: a campaign file's bytes -> campaign::load_campaign, the file placed beside
// deploy's campaigns so that `base: ../scenarios/...` and `held_out_from:` resolve.
#include <cstddef>
#include <cstdint>

#include "app/campaign/campaign_file.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = fdisim::fuzz::write_scratch("campaigns/fuzz-input.yaml", data, size);
  fdisim::fuzz::expect_clear_error([&] { (void)fdisim::campaign::load_campaign(path); });
  return 0;
}
