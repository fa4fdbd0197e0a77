// SPDX-License-Identifier: MIT
// tests/scenario-fingerprints.tsv names files that load as the scenarios it names (its
// fingerprints are checked by the e2e test scenario_fingerprints, tools/check-fingerprints).
#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "config/scenario.h"

namespace {

struct Row {
  std::string old_name, path, fingerprint;
};

std::vector<Row> table_rows() {
  std::ifstream in(std::string(FDISIM_SOURCE_DIR) + "/tests/scenario-fingerprints.tsv");
  REQUIRE(in);
  std::vector<Row> rows;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#' || line.rfind("old_name\t", 0) == 0) continue;
    std::istringstream fields(line);
    Row r;
    std::getline(fields, r.old_name, '\t');
    std::getline(fields, r.path, '\t');
    std::getline(fields, r.fingerprint, '\t');
    rows.push_back(r);
  }
  return rows;
}

}  // namespace

TEST_CASE("every row of the fingerprint table loads as the scenario of its name") {
  const std::vector<Row> rows = table_rows();
  CHECK(rows.size() == 71);  // deploy/scenarios/ at af81088
  for (const Row& r : rows) {
    INFO(r.old_name << " at " << r.path);
    CHECK(r.fingerprint.size() == 16);
    const fdisim::config::Scenario s =
        fdisim::config::load_scenario(std::string(FDISIM_SOURCE_DIR) + "/" + r.path);
    CHECK(s.name == r.old_name);
  }
}
