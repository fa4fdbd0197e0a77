// SPDX-License-Identifier: MIT
// The ConfigError a scenario file is refused with (the test fails if it loads).
#pragma once

#include <catch2/catch.hpp>

#include <stdexcept>
#include <string>

#include "config/config_error.h"
#include "config/scenario.h"

namespace fdisim::testing {

inline config::ConfigError scenario_error(const std::string& path) {
  try {
    (void)config::load_scenario(path);
  } catch (const config::ConfigError& e) {
    return e;
  }
  FAIL("no ConfigError for " << path);
  throw std::logic_error("unreachable");
}

}  // namespace fdisim::testing
