// SPDX-License-Identifier: MIT
// Every DDS topic name of every shipped scenario keeps to the DDS 1.4 topic-name grammar
// (letters, digits, '_', '/'; not beginning with a digit), which Cyclone DDS enforces: a '.'
// there made Cyclone refuse to join (issue 25).
#include <catch2/catch.hpp>

#include <filesystem>
#include <regex>

#include "config/scenario.h"
#include "dds/participant.h"
#include "dds/wiring.h"
#include "tests/dds/process_fixture.h"

namespace fs = std::filesystem;

TEST_CASE("every topic of every shipped scenario has a DDS 1.4 topic name") {
  const std::regex grammar("[A-Za-z_/][A-Za-z0-9_/]*");
  for (const char* name :
       {fdisim::dds::kReportTopic, fdisim::dds::kGrantTopic, fdisim::dds::kScenarioTopic,
        fdisim::dds::kCtlCommandTopic, fdisim::dds::kCtlAckTopic}) {
    CHECK(std::regex_match(name, grammar));
  }
  int topics = 0;
  for (const auto& entry :
       fs::directory_iterator(fdisim::testing::source_path("deploy/scenarios"))) {
    if (entry.path().extension() != ".yaml") continue;
    INFO(entry.path().string());
    const fdisim::dds::Wiring w =
        fdisim::dds::wiring_of(fdisim::config::load_scenario(entry.path().string()));
    for (const auto& t : w.topics) {
      INFO(t.name);
      CHECK(fdisim::dds::wire_topic(t.name).rfind("rt/fdisim/", 0) == 0);
      CHECK(std::regex_match(fdisim::dds::wire_topic(t.name), grammar));
      ++topics;
    }
  }
  CHECK(topics > 50);
}
