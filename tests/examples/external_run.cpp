// SPDX-License-Identifier: MIT
#include "tests/examples/external_run.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "tests/dds/process_fixture.h"

namespace fdisim::testing {

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  REQUIRE(in);
  return nlohmann::json::parse(in);
}

nlohmann::json launched_external_run(const std::string& dir, const std::string& token, int domain,
                                     std::vector<std::string> external) {
  std::filesystem::create_directories(dir);  // for the logs
  Process launch(
      {fdisim_exe(), "launch", source_path("examples/external_diagnoser/scenario.yaml"), "--out",
       dir + "/run", "--domain", std::to_string(domain), "--token", token, "-q"},
      dir + "/launch.log");
  REQUIRE(wait_for_log(launch, "ext is an external diagnoser", 30));
  external.insert(external.end(), {"--domain", std::to_string(domain), "--token", token,
                                   "--last-step", "4000", "--rate-divider", "4"});
  Process process(external, dir + "/external.log");
  INFO(launch.log());
  INFO(process.log());
  REQUIRE(process.wait(120) == 0);
  REQUIRE(launch.wait(60) == 0);
  CHECK(processes_with_arg("--token", token).empty());
  return read_json(dir + "/run/summary.json");
}

}  // namespace fdisim::testing
