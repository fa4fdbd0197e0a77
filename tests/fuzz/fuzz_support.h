// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "config/config_error.h"

// Shared by the libFuzzer targets: a scratch folder that looks like deploy/ (its aircraft,
// scenarios and campaigns) so that relative paths and `base:` in a fuzzed file resolve, and the
// rule every target applies: a reader may refuse an input only with config::ConfigError.
namespace fdisim::fuzz {

/// The scratch folder (made once, removed at exit): aircraft/, scenarios/ and sfdi/ link to the
/// source tree's deploy/ folders; campaigns/ is a real folder whose files link to deploy's.
const std::string& scratch_dir();

/// Writes bytes to scratch_dir()/relative (replacing it) and returns the full path.
std::string write_scratch(const std::string& relative, const std::uint8_t* data, std::size_t size);

/// Runs read(); a config::ConfigError is a clear refusal (fine), anything else thrown is a
/// finding: printed, then abort() so that libFuzzer keeps the input.
template <class F>
void expect_clear_error(F&& read) {
  try {
    read();
  } catch (const config::ConfigError&) {
    // A clear refusal: file, line, key and what was expected.
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz: not a ConfigError: %s\n", e.what());
    std::abort();
  }
}

}  // namespace fdisim::fuzz
