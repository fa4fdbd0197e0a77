// SPDX-License-Identifier: MIT
// Scaling past one machine (docs/CAMPAIGNS.md): two worker processes of the `fdisim`
// executable each run one shard into their own database; `fdisim campaign merge` unions them;
// the union's results equal a local single-process run's (timings excluded).
#include <catch2/catch.hpp>

#include <cstdlib>
#include <string>

#include <sys/wait.h>

#include "app/campaign/campaign_db.h"
#include "tests/campaign/campaign_fixture.h"

using namespace fdisim;
using fdisim::testing::TempDir;

namespace {

std::string fdisim_exe() { return std::string(FDISIM_BINARY_DIR) + "/bin/fdisim"; }

int shell(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string reproducible(const campaign::Database& db) {
  std::string text;
  for (const campaign::RunRow& r : db.runs()) {
    text += std::to_string(r.index) + "|" + std::to_string(r.seed) + "|" + r.fault_class + "|" +
            r.status + "|" + r.error + "|" + r.fingerprint + "|" + r.scenario_yaml + "\n";
  }
  for (const campaign::ResultRow& r : db.results()) {
    auto opt = [](const std::optional<double>& v) { return v ? std::to_string(*v) : "null"; };
    text += std::to_string(r.run) + "|" + std::to_string(r.fault) + "|" + r.diagnoser + "|" +
            r.kind + "|" + r.fault_class + "|" + r.fault_kind + "|" + r.target + "|" +
            std::to_string(r.magnitude) + "|" + std::to_string(r.start_s) + "|" + opt(r.end_s) +
            "|" + std::to_string(r.can_isolate) + "|" + std::to_string(r.detected) + "|" +
            std::to_string(r.alarm_at_start) + "|" + opt(r.detection_delay_s) + "|" +
            opt(r.isolation_delay_s) + "|" + r.isolated_as + "|" +
            std::to_string(r.isolation_correct) + "|" + opt(r.removal_delay_s) + "\n";
  }
  for (const campaign::FalseAlarmRow& f : db.false_alarms()) {
    text += std::to_string(f.run) + "|" + f.diagnoser + "|" + std::to_string(f.count) + "|" +
            std::to_string(f.fault_free_s) + "|" + std::to_string(f.alarm_s) + "\n";
  }
  return text;
}

}  // namespace

TEST_CASE("campaign shards: two worker processes merged equal one local run", "[campaign]") {
  TempDir dir("campaign-shards");
  const std::string file = testing::write_tiny_campaign(dir, 7);
  const std::string d = dir.path.string();
  const std::string exe = fdisim_exe();
  // Both workers at once (in the background), then wait for both.
  const int workers =
      shell("cd '" + d + "' && '" + exe + "' campaign '" + file +
            "' --shard 0/2 --db part-0.sqlite -q --jobs 1 & p0=$!; cd '" + d + "' && '" + exe +
            "' campaign '" + file +
            "' --shard 1/2 --db part-1.sqlite -q --jobs 1 & p1=$!; wait $p0 && wait $p1");
  REQUIRE(workers == 0);
  REQUIRE(shell("cd '" + d + "' && '" + exe +
                "' campaign merge union.sqlite part-0.sqlite part-1.sqlite > /dev/null") == 0);
  REQUIRE(shell("cd '" + d + "' && '" + exe + "' campaign '" + file +
                "' --db local.sqlite -q --jobs 2") == 0);

  const campaign::Database part0(d + "/part-0.sqlite");
  const campaign::Database merged(d + "/union.sqlite");
  const campaign::Database local(d + "/local.sqlite");
  CHECK(part0.recorded_runs() == std::set<int>{0, 2, 4, 6});
  CHECK(merged.recorded_runs().size() == 7);
  CHECK(merged.results().size() == local.results().size());
  CHECK(reproducible(merged) == reproducible(local));
  CHECK(merged.step_costs().size() == 1);
  CHECK(merged.step_costs()[0].steps == local.step_costs()[0].steps);

  // Merging a part again changes nothing; a part of another campaign is refused.
  REQUIRE(shell("cd '" + d + "' && '" + exe +
                "' campaign merge union.sqlite part-1.sqlite > /dev/null") == 0);
  CHECK(reproducible(campaign::Database(d + "/union.sqlite")) == reproducible(local));
  dir.write("other.yaml", testing::tiny_campaign_yaml(2) + "# another file\n");
  REQUIRE(shell("cd '" + d + "' && '" + exe + "' campaign other.yaml --db other.sqlite -q") == 0);
  CHECK(shell("cd '" + d + "' && '" + exe +
              "' campaign merge union.sqlite other.sqlite 2> /dev/null") != 0);
}
