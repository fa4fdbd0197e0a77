// SPDX-License-Identifier: MIT
// `fdisim sfdi-tune` is deterministic: regenerating deploy/sfdi/weights.txt with the command
// the README gives yields the committed file byte for byte.
#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>
#include <string>

#include "app/cli/sfdi_tune_command.h"

TEST_CASE("sfdi-tune regenerates deploy/sfdi/weights.txt identically", "[sfdi][e2e]") {
  fdisim::cli::SfdiTuneOptions o;
  o.scenarios = {std::string(FDISIM_SOURCE_DIR) + "/deploy/sfdi/sfdi-tune.yaml"};
  o.runs = 2;
  o.seed = 1000;
  o.margin = 0.8;
  const std::string text = fdisim::cli::sfdi_tune(o);
  std::ifstream in(std::string(FDISIM_SOURCE_DIR) + "/deploy/sfdi/weights.txt", std::ios::binary);
  std::ostringstream committed;
  if (in) committed << in.rdbuf();
  if (text != committed.str()) {
    // Left for inspection (and for `cp` when the change is intended).
    std::ofstream(std::string(FDISIM_BINARY_DIR) + "/sfdi_weights_regenerated.txt") << text;
  }
  REQUIRE(in);
  CHECK(text == committed.str());
}
