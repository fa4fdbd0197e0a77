// SPDX-License-Identifier: MIT
// The tools' loop (smac_loop.h) is the framework's loop: it flies smac-fdi-paper exactly as
// the embedded run does. What smac_fdi_lambda and the probes tune on it therefore holds in the
// scenarios. (Phase 5 tuned the stiff yaw loop's rudder on a loop one base step fresher than
// the framework's, and with the tool's signal gain read as a factor; neither showed until a
// healthy rudder was tested in the framework.)
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "app/harness/harness.h"
#include "config/diagnoser_kinds.h"
#include "diagnosis/smac_fdi/smac_fdi_diagnoser.h"
#include "smac_loop.h"
#include "smac_scenario_run.h"

using namespace fdisim;

SCENARIO("SmacLoop reproduces the embedded run of smac-fdi-paper bit for bit", "[e2e]") {
  const config::Scenario scenario =
      config::load_scenario(testing::smac_scenario_path("smac-fdi-paper"));
  harness::Overrides o;
  o.duration_s = 150.0;  // the aileron faults and the rudder's
  const harness::Result run = harness::run(scenario, o);
  const harness::Table& d = run.signals.at("diagnosis_smac");

  // The same loop without middleware: the scenario's seed, gains, faults and the kind's own
  // diagnoser parameters.
  testing::SmacLoopSetup setup;
  setup.seed = scenario.seed;
  setup.autopilot_gains = scenario.autopilot.gains;
  REQUIRE(scenario.faults.size() == 5);
  for (const config::FaultSpec& f : scenario.faults) {
    REQUIRE(f.kind_name() == "stuck");
    setup.faults.push_back(testing::stuck_fault(
        scenario.aircraft.surface_index(f.surface), f.surface_fault.angle_rad / testing::kDegToRad,
        static_cast<double>(f.start_ns) * 1e-9, static_cast<double>(f.end_ns) * 1e-9));
  }
  const model::TrimPoint trim =
      model::trim_straight_and_level(model::AircraftModel(scenario.aircraft), scenario.trim);
  const auto kind = config::make_diagnoser(scenario, scenario.diagnosers.at(0), trim);
  const auto params =
      dynamic_cast<const diagnosis::smac_fdi::SmacFdiDiagnoser&>(*kind).fdi().params();
  setup.adjust = [&params](diagnosis::smac_fdi::SmacFdi::Params& p) { p = params; };
  testing::SmacLoop loop(setup);

  const auto step = d.column("step");
  const std::vector<std::string> compared = {
      "gamma2_radps",        "residual_p_radps",     "residual_r_radps",  "excitation_rad",
      "lambda_aileron1_rad", "lambda_elevator2_rad", "lambda_rudder_rad", "isolated",
      "under_test"};
  std::vector<std::vector<double>> recorded;
  for (const std::string& c : compared) recorded.push_back(d.column(c));
  REQUIRE(step.size() > 7000);
  std::size_t differing = 0, first = 0;
  for (std::size_t row = 0; row < step.size(); ++row) {
    while (loop.k() < static_cast<std::int64_t>(step[row])) loop.step();
    const auto& out = loop.fdi_out();
    const double mine[] = {out.gamma2_radps,
                           out.residual_radps[0],
                           out.residual_radps[2],
                           out.excitation_value_rad,
                           out.lambda_rad[0],
                           out.lambda_rad[3],
                           out.lambda_rad[4],
                           static_cast<double>(out.isolated_surface),
                           static_cast<double>(out.surface_under_test)};
    for (std::size_t c = 0; c < compared.size(); ++c) {
      if (mine[c] != recorded[c][row]) {
        if (differing++ == 0) first = row;
      }
    }
  }
  INFO("first difference at step " << (differing > 0 ? step[first] : -1.0));
  CHECK(differing == 0);
}
