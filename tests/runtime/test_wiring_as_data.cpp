// SPDX-License-Identifier: MIT
// Wiring as data: every component kind declares its ports from the scenario without being
// built, the built component has exactly that declaration, the wiring check runs on the
// declarations alone, and the scoring is a step of its own over what the recorder recorded.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "app/run/run_files.h"
#include "app/run/scores.h"
#include "app/run/simulation.h"
#include "components/assembly.h"
#include "components/block_params.h"
#include "config/diagnoser_changes.h"
#include "config/diagnoser_kinds.h"
#include "config/scenario.h"
#include "runtime/dataflow.h"
#include "tests/support/temp_dir.h"

using namespace fdisim;

namespace {

config::Scenario load(const std::string& path) {
  return config::load_scenario(std::string(FDISIM_SOURCE_DIR) + "/" + path);
}

const runtime::PortDecl* port(const runtime::ComponentDecl& d, runtime::Direction dir,
                              const std::string& topic) {
  return d.find(dir, topic);
}

}  // namespace

SCENARIO("a built component has the declaration its kind computes without building it") {
  // Between them: faults of both kinds, wind, redundant sensors, an MRAC, exciting and
  // passive diagnosers, a reconfiguring autopilot, scheduled swaps.
  const char* files[] = {
      "deploy/scenarios/straight-and-level.yaml",  "deploy/scenarios/fault-catalogue.yaml",
      "deploy/scenarios/sensor-faults.yaml",       "deploy/scenarios/wind-dryden.yaml",
      "deploy/scenarios/mrac-jam-mrac.yaml",       "deploy/scenarios/smac-fdi-paper.yaml",
      "deploy/scenarios/emmae-aileron2-lock.yaml", "deploy/scenarios/sfdi-fault-free.yaml",
      "deploy/scenarios/swap-reconfigure-on.yaml", "tests/scenarios/redundant-gyros.yaml"};
  for (const char* file : files) {
    INFO(file);
    const config::Scenario s = load(file);
    const runtime::Membership membership = config::membership_of(s);
    assembly::BuildContext context;
    context.trim = setup::trim_for(s);
    context.membership = &membership;
    for (const std::string& name : assembly::component_names(s)) {
      INFO(name);
      const runtime::ComponentDecl declared = assembly::declaration(s, name);
      CHECK(assembly::make_component(s, context, name)->declaration() == declared);
      CHECK(declared.writes_files == (name == "recorder"));
    }
    CHECK_NOTHROW(runtime::check_dataflow(assembly::declarations(s)));
  }
}

SCENARIO("the declarations carry what the scenario decides") {
  GIVEN("a scenario without faults, wind or redundant sensors") {
    const config::Scenario s = load("deploy/scenarios/straight-and-level.yaml");
    const runtime::ComponentDecl plant = assembly::declaration(s, "plant");
    THEN("the plant declares neither fault_events nor wind, and reads commands a step late") {
      CHECK(port(plant, runtime::Direction::output, "fault_events") == nullptr);
      CHECK(port(plant, runtime::Direction::output, "wind") == nullptr);
      const runtime::PortDecl* commands =
          port(plant, runtime::Direction::input, "actuator_commands");
      REQUIRE(commands != nullptr);
      CHECK(commands->edge == runtime::Edge::previous_step);
      CHECK(commands->need == runtime::Need::optional);
    }
  }
  GIVEN("an exciting diagnoser (SMAC-FDI)") {
    const config::Scenario s = load("deploy/scenarios/smac-fdi-paper.yaml");
    const std::string name = s.diagnosers.at(0).name;
    THEN("it publishes its excitation and the plant reads it only while it is active") {
      CHECK(port(assembly::declaration(s, name), runtime::Direction::output, "excitation/" + name));
      const runtime::PortDecl* in =
          port(assembly::declaration(s, "plant"), runtime::Direction::input, "excitation/" + name);
      REQUIRE(in != nullptr);
      CHECK(in->use == runtime::Use::while_active);
    }
  }
  GIVEN("a diagnoser of kind external") {
    const config::Scenario s = load("examples/external_diagnoser/scenario.yaml");
    const runtime::ComponentDecl ext = assembly::declaration(s, "ext");
    THEN("its ports come from its params; there is nothing to build") {
      REQUIRE(ext.ports.size() == 2);
      CHECK(port(ext, runtime::Direction::input, "sensor_readings"));
      CHECK(port(ext, runtime::Direction::output, "diagnosis/ext"));
      CHECK(ext.rate_divider == 4);
      assembly::BuildContext context;
      context.trim = setup::trim_for(s);
      CHECK_THROWS_WITH(assembly::make_component(s, context, "ext"), Catch::Contains("external"));
      CHECK_NOTHROW(runtime::check_dataflow(assembly::declarations(s)));
    }
  }
}

SCENARIO("scoring the recorder's files gives the scores of scoring as it records") {
  // SMAC-FDI throughout, EMMAE removed and added again: its second presence starts a new
  // alarm run in its scorer.
  config::Scenario s = load("deploy/scenarios/swap-smac-emmae.yaml");
  s.diagnoser_changes = {{"add", "emmae", 800}, {"remove", "emmae", 2400}, {"add", "emmae", 3200}};
  testing::TempDir dir("scores");
  RunOptions options;
  options.record_dir = dir.path.string();
  const RunResult in_process = run_in_process(s, options);
  REQUIRE(in_process.has_metrics);
  REQUIRE(in_process.diagnosers.size() == 2);

  RunResult from_files = in_process;
  from_files.has_metrics = false;
  from_files.metrics = {};
  from_files.diagnosers.clear();
  const runtime::Membership membership = config::membership_of(s);
  REQUIRE(run::score_run_directory(dir.path.string(), s, membership, in_process.trim, from_files));
  CHECK(run::summary_json(s, from_files) == run::summary_json(s, in_process));
  CHECK(from_files.metrics.samples == in_process.metrics.samples);

  WHEN("the run directory holds no recording") {
    testing::TempDir empty("scores-empty");
    RunResult none;
    THEN("there is nothing to score") {
      CHECK_FALSE(
          run::score_run_directory(empty.path.string(), s, membership, in_process.trim, none));
      CHECK_FALSE(none.has_metrics);
    }
  }
}

SCENARIO("a run without the components that publish nothing has no scores") {
  const config::Scenario s = load("deploy/scenarios/smac-fdi-paper.yaml");
  RunOptions options;
  options.with_sinks = false;
  const RunResult r = run_in_process(s, options);
  CHECK_FALSE(r.has_metrics);
  CHECK(r.diagnosers.empty());
  for (const std::string& name : r.schedule) CHECK(name != "recorder");
}

SCENARIO("a diagnoser's targets and signals come from its params, as the built scheme has them") {
  // Every kind with a scheme of fdisim's: SMAC-FDI (with and without lock-in), SFDI, MMAE with
  // its thesis and linearised banks, EMMAE.
  namespace fs = std::filesystem;
  std::vector<std::string> files;
  for (const char* folder :
       {"deploy/scenarios", "deploy/sfdi", "tests/papers/rupp", "tests/papers/smac-fdi"}) {
    for (const fs::directory_entry& e :
         fs::directory_iterator(fs::path(FDISIM_SOURCE_DIR) / folder)) {
      if (e.path().extension() == ".yaml" &&
          e.path().filename().string().find("base") == std::string::npos) {
        files.push_back(fs::relative(e.path(), FDISIM_SOURCE_DIR).string());
      }
    }
  }
  int compared = 0;
  for (const std::string& file : files) {
    const config::Scenario s = load(file);
    const model::TrimPoint trim = setup::trim_for(s);
    for (const config::DiagnoserSpec& d : s.diagnosers) {
      if (d.kind == "external") continue;
      INFO(file << ": " << d.name);
      const diagnosis::DiagnoserNames n = config::diagnoser_names(s, d, trim);
      const std::unique_ptr<diagnosis::Diagnoser> built = config::make_diagnoser(s, d, trim);
      CHECK(n.targets == built->target_names());
      CHECK(n.signals == built->signal_names());
      ++compared;
    }
  }
  CHECK(compared >= 20);
}
