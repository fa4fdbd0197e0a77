// SPDX-License-Identifier: MIT
// config::first_difference: the key a refused member's scenario differs at (issue 25).
#include <catch2/catch.hpp>

#include "config/scenario_diff.h"

using fdisim::config::first_difference;

TEST_CASE("first_difference names the first key that differs, with both values") {
  const std::string run = "name: a\ncomponents:\n  sensors: {noise: true, rate_divider: 1}\n";
  CHECK(first_difference(run, run).empty());
  CHECK(first_difference("name: a\ncomponents:\n  sensors: {noise: false, rate_divider: 2}\n",
                         run) == "components.sensors.noise (here false, the run's true)");
  CHECK(first_difference("name: a\ncomponents:\n  sensors: {noise: true}\n", run) ==
        "components.sensors.rate_divider (here absent, the run's 1)");
  CHECK(first_difference("name: a\nextra: 3\ncomponents:\n  sensors: {noise: true, "
                         "rate_divider: 1}\n",
                         run) == "extra (here 3, the run's absent)");
  CHECK(first_difference("faults: [{kind: a}, {kind: b}]\n", "faults: [{kind: a}, {kind: c}]\n") ==
        "faults[1].kind (here b, the run's c)");
  CHECK(first_difference("faults: [{kind: a}]\n", "faults: [{kind: a}, {kind: c}]\n") ==
        "faults[1] (here absent, the run's {kind: c})");
  CHECK(first_difference("a: [1\n", run) == "the run's scenario (not YAML)");
}
