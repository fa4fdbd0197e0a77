// SPDX-License-Identifier: MIT
// Rate settings that would make a run meaningless are refused when the scenario is read.
#include <catch2/catch.hpp>

#include "tests/support/scenario_error.h"

#include <string>

#include "config/config_error.h"
#include "config/rate_checks.h"
#include "config/scenario.h"
#include "tests/support/temp_dir.h"

using Catch::Matchers::Contains;
using fdisim::config::ConfigError;
using fdisim::config::load_scenario;

namespace {

const std::string kBase =
    std::string(FDISIM_SOURCE_DIR) + "/deploy/scenarios/straight-and-level.yaml";

ConfigError error_of(const std::string& path) { return fdisim::testing::scenario_error(path); }

}  // namespace

SCENARIO("a base step too long for the aircraft's fastest mode is refused at base_rate_hz") {
  fdisim::testing::TempDir dir("rates");
  // base_rate_hz 1 integrated this aircraft into NaN from step 4 and the run said ok.
  const std::string path =
      dir.write("s.yaml", "name: s\nbase: " + kBase + "\nbase_rate_hz: 1\nduration_s: 20\n");
  const ConfigError e = error_of(path);
  CHECK(e.line() == 3);
  CHECK(e.key() == "base_rate_hz");
  CHECK_THAT(e.message(), Contains("cannot integrate") && Contains("at least 5 steps per second"));
  // Substeps shorten the step the plant integrates with: 1 Hz with 10 substeps is 0.1 s.
  const std::string substeps = dir.write(
      "t.yaml", "name: t\nbase: " + kBase +
                    "\nbase_rate_hz: 1\nduration_s: 20\ncomponents: {plant: {substeps: 10}}\n");
  CHECK_NOTHROW(load_scenario(substeps));
}

SCENARIO("every shipped base step integrates its aircraft with a margin") {
  const fdisim::config::Scenario s = load_scenario(kBase);
  const double fastest = fdisim::config::detail::fastest_mode_radps(s);
  CHECK(fastest > 1.0);  // the roll mode, at least
  CHECK(static_cast<double>(s.dt_ns) * 1e-9 * fastest < 0.5);
}

SCENARIO("a recorder that would record one row is refused at its rate_divider") {
  fdisim::testing::TempDir dir("rates");
  const std::string path = dir.write(
      "s.yaml", "name: s\nbase: " + kBase +
                    "\nduration_s: 10\ncomponents:\n  recorder: {rate_divider: 1000000}\n");
  const ConfigError e = error_of(path);
  CHECK(e.line() == 5);
  CHECK(e.key() == "components.recorder.rate_divider");
  CHECK_THAT(e.message(), Contains("fewer than two rows"));
}
