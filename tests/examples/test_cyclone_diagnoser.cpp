// SPDX-License-Identifier: MIT
// The external diagnoser in C with Cyclone DDS 0.10 (examples/cyclone_diagnoser) joins a run of
// `fdisim launch` (Fast DDS) as the scenario's diagnoser of kind external: the run completes, its
// verdicts are scored, and the fingerprint equals the one the C++ example (Fast DDS) gives with
// the same options: the protocol, not one vendor, carries the run (issue 25).
#include <catch2/catch.hpp>

#include <unistd.h>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "dds/launch/shm_cleanup.h"
#include "tests/dds/process_fixture.h"
#include "tests/examples/external_run.h"

using namespace fdisim::testing;

TEST_CASE("a Cyclone DDS diagnoser in C joins a launched run, is scored, and matches the C++ one") {
  const auto shm = fdisim::launch::fastdds_shm_files();
  const std::string token = std::to_string(::getpid()) + "3";
  const std::string dir = scratch_dir("cyclone-diagnoser");
  const int domain = claim_test_domain();
  const nlohmann::json cyclone =
      launched_external_run(dir + "/cyclone", token, domain, {FDISIM_CYCLONE_DIAGNOSER});
  CHECK(cyclone["verdict"] == "ok");
  CHECK(cyclone["steps"] == 4000);
  const nlohmann::json d = cyclone["diagnosis"]["ext"];
  CHECK(d["kind"] == "external");
  CHECK(d["false_alarms"] == 0);
  CHECK(d["faults"][0]["isolated_as"] == "p");
  CHECK(d["faults"][0]["isolation_correct"] == true);

  const nlohmann::json fast_dds = launched_external_run(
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
