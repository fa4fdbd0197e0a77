// SPDX-License-Identifier: MIT
// The external diagnoser in C with Cyclone DDS 0.10 (examples/cyclone_diagnoser) joins a run of
// `fdisim launch` (Fast DDS) as the scenario's diagnoser of kind external: the run completes, its
// verdicts are scored, and the fingerprint equals the one the C++ example (Fast DDS) gives with
// the same options: the protocol, not one vendor, carries the run (issue 25).
#include <catch2/catch.hpp>

#include <unistd.h>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "dds/launch/shm_cleanup.h"
#include "tests/dds/process_fixture.h"

using namespace fdisim::testing;

namespace {

const std::string kScenario = source_path("examples/external_diagnoser/scenario.yaml");

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  REQUIRE(in);
  return nlohmann::json::parse(in);
}

/// One launched run with `external` (its own options appended) started beside it.
nlohmann::json launched_run(const std::string& dir, const std::string& token, int domain,
                            std::vector<std::string> external_args) {
  Process launch({fdisim_exe(), "launch", kScenario, "--out", dir + "/run", "--domain",
                  std::to_string(domain), "--token", token, "-q"},
                 dir + "/launch.log");
  const std::vector<std::string> run_args{
      "--domain", std::to_string(domain), "--token", token, "--last-step",
      "4000",     "--rate-divider",       "4"};
  external_args.insert(external_args.end(), run_args.begin(), run_args.end());
  Process external(external_args, dir + "/external.log");
  INFO(launch.log());
  INFO(external.log());
  REQUIRE(external.wait(120) == 0);
  REQUIRE(launch.wait(60) == 0);
  CHECK(processes_with_arg("--token", token).empty());
  return read_json(dir + "/run/summary.json");
}

}  // namespace

TEST_CASE("a Cyclone DDS diagnoser in C joins a launched run, is scored, and matches the C++ one") {
  const auto shm = fdisim::launch::fastdds_shm_files();
  const std::string token = std::to_string(::getpid()) + "3";
  const std::string dir = scratch_dir("cyclone-diagnoser");
  const int domain = claim_test_domain();
  const nlohmann::json cyclone =
      launched_run(dir + "/cyclone", token, domain, {FDISIM_CYCLONE_DIAGNOSER});
  CHECK(cyclone["verdict"] == "ok");
  CHECK(cyclone["steps"] == 4000);
  const nlohmann::json d = cyclone["diagnosis"]["ext"];
  CHECK(d["kind"] == "external");
  CHECK(d["false_alarms"] == 0);
  CHECK(d["faults"][0]["isolated_as"] == "p");
  CHECK(d["faults"][0]["isolation_correct"] == true);

  const nlohmann::json fast_dds = launched_run(
      dir + "/fastdds", token + "4", domain,
      {FDISIM_EXTERNAL_DIAGNOSER, "--profile", source_path("deploy/dds/localhost.xml")});
  CHECK(fast_dds["verdict"] == "ok");
  CHECK(cyclone["fingerprint"] == fast_dds["fingerprint"]);
  CHECK(stale_shm(shm).empty());
}

TEST_CASE("the Cyclone DDS diagnoser refuses a bad option with a clear message") {
  const std::string dir = scratch_dir("cyclone-bad-option");
  Process bad({FDISIM_CYCLONE_DIAGNOSER, "--domain", "7", "--last-step", "x"}, dir + "/bad.log");
  CHECK(bad.wait(20) == 2);
  CHECK_THAT(bad.log(), Catch::Contains("--last-step: 'x' is not a number"));
}
