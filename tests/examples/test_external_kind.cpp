// SPDX-License-Identifier: MIT
// Kind `external` (docs/SCENARIO.md) and the digest of docs/PROTOCOL.md: the test vector the
// document gives, computed by the runtime and by the external example's own digest code.
#include <catch2/catch.hpp>

#include <fstream>
#include <string>

#include "app/harness/harness.h"
#include "config/config_error.h"
#include "config/scenario.h"
#include "examples/external_diagnoser/digest.h"
#include "fdisim_diagnosis.h"
#include "runtime/digest.h"
#include "runtime/ports.h"
#include "runtime/run_fingerprint.h"
#include "tests/support/temp_dir.h"

namespace {

const std::string kScenario =
    std::string(FDISIM_SOURCE_DIR) + "/examples/external_diagnoser/scenario.yaml";

std::string with_params(const std::string& params) {
  std::ifstream in(kScenario);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find("    params:");
  REQUIRE(at != std::string::npos);
  text = text.substr(0, at) + "    params: " + params + "\n";
  const std::string aircraft = "../../deploy/aircraft/smac-fdi.yaml";
  text.replace(text.find(aircraft), aircraft.size(),
               std::string(FDISIM_SOURCE_DIR) + "/deploy/aircraft/smac-fdi.yaml");
  return text;
}

fdisim::config::Scenario load_text(const std::string& text) {
  const fdisim::testing::TempDir dir("external-kind");
  return fdisim::config::load_scenario(dir.write("scenario.yaml", text));
}

}  // namespace

TEST_CASE("PROTOCOL.md's digest test vector holds for the runtime and the external example") {
  fdisim::msg::Diagnosis d;
  d.header().run_id(0x0123456789abcdefull);
  d.header().step(40);
  d.fault_detected(true);
  d.isolated_target(0);
  d.under_test(-1);
  d.signal_count(4);
  d.signals()[0] = 0.5;
  d.signals()[1] = -0.25;
  d.signals()[3] = 0.0349;
  const std::uint64_t sample = fdisim::runtime::sample_digest(d);
  CHECK(fdisim::runtime::to_hex(sample) == "029cfff2b77b80bc");
  fdisim::runtime::StepDigest step;
  step.fold(sample);
  CHECK(fdisim::runtime::to_hex(step.take()) == "b3eabc514d87652b");
  CHECK(external::sample_digest(d) == sample);
  CHECK(fdisim::runtime::to_hex(external::step_digest(sample)) == "b3eabc514d87652b");
}

TEST_CASE("kind external reads targets, signals and inputs strictly") {
  const fdisim::config::Scenario s = load_text(with_params(
      "{targets: [p, q, r], signals: [a, b], inputs: [actuator_commands, sensor_readings]}"));
  REQUIRE(s.diagnosers.size() == 1);
  CHECK(s.diagnosers[0].kind == "external");
  CHECK(s.diagnosers[0].kind_line == 24);
  CHECK_THROWS_WITH(load_text(with_params("{targets: [p, nose_gear]}")),
                    Catch::Contains("scenario.yaml:26:") && Catch::Contains("target 'nose_gear'"));
  CHECK_THROWS_WITH(load_text(with_params("{signals: [a]}")), Catch::Contains("targets"));
  CHECK_THROWS_WITH(load_text(with_params("{targets: [p], inputs: [wind]}")),
                    Catch::Contains("wind"));
  CHECK_THROWS_WITH(load_text(with_params("{targets: [p], colour: red}")),
                    Catch::Contains("unknown key 'colour'"));
}

TEST_CASE("a run in one process refuses an external diagnoser, naming the file and line") {
  CHECK_THROWS_AS(fdisim::harness::run_scenario(kScenario, {}), fdisim::config::ConfigError);
  CHECK_THROWS_WITH(fdisim::harness::run_scenario(kScenario, {}),
                    Catch::Contains("scenario.yaml:24:") && Catch::Contains("is external"));
}
