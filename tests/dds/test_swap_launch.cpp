// SPDX-License-Identifier: MIT
// Swapping diagnosers in launched runs: a scheduled swap SMAC-FDI -> EMMAE -> SMAC-FDI, and
// live `fdisim ctl` changes; each replayed with `fdisim run RUN/scenario.yaml`.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "dds/launch/shm_cleanup.h"
#include "process_fixture.h"

using namespace fdisim::testing;

namespace {

const std::string kSwap = source_path("deploy/scenarios/swap-smac-emmae.yaml");
const std::string kLive = source_path("tests/dds/short-swap-live.yaml");

nlohmann::json json_file(const std::string& path) {
  std::ifstream in(path);
  REQUIRE(in);
  return nlohmann::json::parse(in);
}

std::vector<std::vector<std::string>> csv(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

std::string replay_fingerprint(const std::string& run_dir, const std::string& dir) {
  Process replay({fdisim_exe(), "run", run_dir + "/scenario.yaml", "--out", dir, "-q"},
                 dir + ".log");
  REQUIRE(replay.wait(120) == 0);
  return json_file(dir + "/summary.json")["fingerprint"];
}

}  // namespace

TEST_CASE("launched: SMAC-FDI swapped for EMMAE and back, no missed step, replay identical") {
  const auto shm = fdisim::launch::fastdds_shm_files();
  const std::string dir = scratch_dir("swap-launch");
  const int domain = claim_test_domain();
  Process launch({fdisim_exe(), "launch", kSwap, "--out", dir + "/launch", "--domain",
                  std::to_string(domain), "-q"},
                 dir + "/launch.log");
  REQUIRE(launch.wait(120) == 0);
  const nlohmann::json s = json_file(dir + "/launch/summary.json");
  CHECK(s["verdict"] == "ok");
  CHECK(s["steps"] == 6000);
  CHECK(s["last_complete_step"] == 6000);
  for (const auto& [member, completed] : s["completed_step"].items()) {
    INFO(member);
    CHECK(completed == 6000);  // every member through the last step: none missed
  }
  // The switch at the recorded steps.
  const auto changes = csv(dir + "/launch/diagnoser_changes.csv");
  REQUIRE(changes.size() == 4);
  CHECK(changes[1] == std::vector<std::string>{"1600", "8", "add", "emmae"});
  CHECK(changes[2] == std::vector<std::string>{"2400", "12", "activate", "emmae"});
  CHECK(changes[3] == std::vector<std::string>{"4800", "24", "activate", "smac"});
  const auto emmae = csv(dir + "/launch/diagnosis_emmae.csv");
  REQUIRE(emmae.size() > 2);
  CHECK(emmae[1][1] == "1600");  // first row at its join step (t_s, step, ...)
  const nlohmann::json manifest = json_file(dir + "/launch/manifest.json");
  CHECK(manifest["membership_changes"].size() == 3);
  // Same fingerprint in one process from the run's own record.
  CHECK(replay_fingerprint(dir + "/launch", dir + "/replay") == s["fingerprint"]);
  CHECK(processes_with_arg("--domain", std::to_string(domain)).empty());
  CHECK(stale_shm(shm).empty());
}

TEST_CASE(
    "launched: a live fdisim ctl change is applied at a step beyond the grant, recorded, "
    "replayed") {
  const auto shm = fdisim::launch::fastdds_shm_files();
  const std::string dir = scratch_dir("swap-ctl");
  const int domain = claim_test_domain();
  const std::string d = std::to_string(domain);
  // Paced at 2x real time so that the run is still going when the commands arrive.
  Process launch({fdisim_exe(), "launch", kLive, "--out", dir + "/launch", "--domain", d, "--speed",
                  "2", "--window", "64"},
                 dir + "/launch.log");
  REQUIRE(wait_for_log(launch, "coordinator: smac ready", 60));
  auto ctl = [&](std::vector<std::string> args, const std::string& name) {
    std::vector<std::string> a{fdisim_exe(), "ctl"};
    a.insert(a.end(), args.begin(), args.end());
    a.insert(a.end(), {"--domain", d});
    Process p(a, dir + "/" + name + ".log");
    const int code = p.wait(30);
    return std::make_pair(code, p.log());
  };
  // Bad input first: clear refusals, the run goes on.
  const auto unknown = ctl({"activate", "sfdi"}, "unknown");
  CHECK(unknown.first == 1);
  CHECK_THAT(unknown.second, Catch::Contains("unknown diagnoser"));
  const auto active = ctl({"remove", "smac"}, "remove-active");
  CHECK(active.first == 1);
  CHECK_THAT(active.second, Catch::Contains("active diagnoser"));
  const auto swap = ctl({"activate", "emmae"}, "activate");
  REQUIRE(swap.first == 0);
  CHECK_THAT(swap.second, Catch::Contains("accepted: activate 'emmae' at step"));
  const auto removed = ctl({"remove", "smac"}, "remove");
  REQUIRE(removed.first == 0);
  const auto again = ctl({"activate", "smac"}, "activate-removed");
  CHECK(again.first == 1);
  CHECK_THAT(again.second, Catch::Contains("removed"));
  REQUIRE(launch.wait(90) == 0);

  const nlohmann::json s = json_file(dir + "/launch/summary.json");
  CHECK(s["verdict"] == "ok");
  CHECK(s["last_complete_step"] == 3200);
  const nlohmann::json m = json_file(dir + "/launch/manifest.json");
  REQUIRE(m["live_changes"].size() == 2);
  const std::int64_t at = m["live_changes"][0]["step"];
  const std::int64_t gone = m["live_changes"][1]["step"];
  CHECK(at % 4 == 0);
  CHECK(at > 0);
  CHECK(gone >= at);
  // SMAC-FDI's rows stop at its removal; the record replays to the launched fingerprint.
  const auto smac = csv(dir + "/launch/diagnosis_smac.csv");
  CHECK(std::stoll(smac.back()[1]) == gone - 4);
  const auto changes = csv(dir + "/launch/diagnoser_changes.csv");
  REQUIRE(changes.size() == 3);
  CHECK(changes[1][0] == std::to_string(at));
  CHECK(changes[1][2] == "activate");
  CHECK(replay_fingerprint(dir + "/launch", dir + "/replay") == s["fingerprint"]);
  CHECK(processes_with_arg("--domain", d).empty());
  CHECK(stale_shm(shm).empty());
}

TEST_CASE("fdisim ctl without a run says so") {
  const std::string dir = scratch_dir("swap-ctl-none");
  const std::string domain = std::to_string(claim_test_domain());
  Process p({fdisim_exe(), "ctl", "status", "--domain", domain, "--timeout", "1"},
            dir + "/ctl.log");
  CHECK(p.wait(20) == 3);
  CHECK_THAT(p.log(), Catch::Contains("no coordinator on domain " + domain));
}
