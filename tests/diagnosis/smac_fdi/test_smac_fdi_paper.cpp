// SPDX-License-Identifier: MIT
// SMAC-FDI Sec. 4 in the closed loop (plant, Table 1 sensors, autopilot at 200 Hz, SmacFdi at
// 50 Hz, torques underestimated by 25%, no wind), seed 1. The paper reports detection within
// 1 s, isolation within about 4 s, removal within 2 s, no false alarm. What this loop meets is
// asserted; the rest is bounded by what was measured (README of diagnosis/smac_fdi).
#include <catch2/catch.hpp>

#include "smac_fdi_paper_run.h"

using namespace fdisim::testing;

SCENARIO("SMAC-FDI on the paper's Sec. 4 fault sequence", "[e2e]") {
  SmacLoopSetup setup;
  setup.faults = paper_faults();
  const PaperRun run = run_smac(setup, 300.0);
  print_result(run, smac_aircraft());
  REQUIRE(run.result.faults.size() == 5);
  THEN("there is no false alarm") { CHECK(run.result.false_alarm_times_s.empty()); }
  THEN("every fault is detected and isolated as the right surface, and its removal seen") {
    for (const FaultResult& f : run.result.faults) {
      INFO("surface " << f.fault.surface);
      CHECK(f.detection_delay_s.has_value());
      CHECK(f.isolated_as == f.fault.surface);
      REQUIRE(f.removal_delay_s.has_value());
      CHECK(*f.removal_delay_s < 2.0);  // paper: < 2 s
    }
  }
  THEN("aileron and elevator faults are detected within 1.2 s and isolated within 4 s") {
    for (int i : {0, 1, 3, 4}) {
      const FaultResult& f = run.result.faults[static_cast<std::size_t>(i)];
      INFO("surface " << f.fault.surface);
      REQUIRE(f.detection_delay_s.has_value());
      CHECK(*f.detection_delay_s < 1.2);  // paper: 1 s; measured 0.64-1.12 s
      REQUIRE(f.isolation_delay_s.has_value());
      CHECK(*f.isolation_delay_s < 4.0);  // paper: about 4 s
    }
  }
  THEN("the -1 deg rudder fault is found before it ends (paper: 1 s / 4 s, not met here)") {
    const FaultResult& f = run.result.faults[2];
    REQUIRE(f.isolation_delay_s.has_value());
    CHECK(*f.isolation_delay_s < 15.0);  // measured 10.1 s (detection 9.4 s)
  }
}

SCENARIO("SMAC-FDI raises no alarm in 300 s of fault-free flight", "[e2e]") {
  SmacLoopSetup setup;
  const PaperRun run = run_smac(setup, 300.0);
  print_result(run, smac_aircraft());
  CHECK(run.result.false_alarm_times_s.empty());
  CHECK(run.samples.size() == 300 * 50);
}
