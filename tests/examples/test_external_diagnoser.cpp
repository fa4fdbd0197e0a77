// SPDX-License-Identifier: MIT
// The external diagnoser (examples/external_diagnoser), a process built from the IDL alone,
// joins `fdisim launch` as the scenario's diagnoser of kind external: the run completes, its
// verdicts are scored in summary.json, and a second run gives the same fingerprint.
#include <catch2/catch.hpp>

#include <unistd.h>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "dds/launch/shm_cleanup.h"
#include "tests/dds/process_fixture.h"
#include "tests/examples/external_run.h"

using namespace fdisim::testing;

namespace {

const std::string kScenario = source_path("examples/external_diagnoser/scenario.yaml");
const std::vector<std::string> kExternal{FDISIM_EXTERNAL_DIAGNOSER, "--profile",
                                         source_path("deploy/dds/localhost.xml")};

}  // namespace

TEST_CASE("an external diagnoser built from the IDL alone joins a launched run and is scored") {
  const auto shm = fdisim::launch::fastdds_shm_files();
  const std::string token = std::to_string(::getpid()) + "1";
  const std::string dir = scratch_dir("external-diagnoser");
  const int domain = claim_test_domain();
  const nlohmann::json first = launched_external_run(dir + "/1", token, domain, kExternal);
  CHECK(first["verdict"] == "ok");
  CHECK(first["steps"] == 4000);
  const nlohmann::json d = first["diagnosis"]["ext"];
  CHECK(d["kind"] == "external");
  CHECK(d["false_alarms"] == 0);
  const nlohmann::json f = d["faults"][0];
  CHECK(f["isolated_as"] == "p");
  CHECK(f["isolation_correct"] == true);
  CHECK(f["detection_delay_s"].get<double>() < 2.0);
  CHECK(f["removal_delay_s"].get<double>() < 2.0);

  // The same domain again, right after the first run's participants exited (this once hung
  // about 1 in 10 repeats: a lock-order deadlock in the members' start-up, now fixed).
  const nlohmann::json second = launched_external_run(dir + "/2", token + "2", domain, kExternal);
  CHECK(second["fingerprint"] == first["fingerprint"]);
  CHECK(stale_shm(shm).empty());
}

TEST_CASE("fdisim run refuses an external diagnoser at its line in the scenario") {
  const std::string dir = scratch_dir("external-refused");
  Process run({fdisim_exe(), "run", kScenario, "--out", dir + "/run", "-q"}, dir + "/run.log");
  CHECK(run.wait(60) == 2);
  CHECK_THAT(run.log(), Catch::Contains("scenario.yaml:24:") &&
                            Catch::Contains("diagnoser 'ext' is external") &&
                            Catch::Contains("fdisim launch"));
}

TEST_CASE("fdisim component refuses to stand in for an external diagnoser") {
  const std::string dir = scratch_dir("external-component");
  Process member({fdisim_exe(), "component", "ext", kScenario, "--domain",
                  std::to_string(claim_test_domain())},
                 dir + "/component.log");
  CHECK(member.wait(60) == 2);
  CHECK_THAT(member.log(), Catch::Contains("scenario.yaml:24") && Catch::Contains("kind external"));
}
