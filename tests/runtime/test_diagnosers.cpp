// SPDX-License-Identifier: MIT
// The diagnoser framework end to end in one process, with two small schemes defined here:
// the scenario section, the component, excitation into the plant, the recorder's CSV and the
// summary's scores.
#include <catch2/catch.hpp>

#include "tests/support/temp_dir.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "app/run/simulation.h"
#include "config/config_error.h"
#include "config/diagnoser_kinds.h"
#include "config/scenario.h"
#include "numerics/units.h"

using namespace fdisim;

namespace {

using fdisim::numerics::kDegToRad;

// Flags a surface whose position departs from its command by more than a threshold for
// `confirm` consecutive steps: the simplest actuator FDI there is.
class TrackingResidual final : public diagnosis::Diagnoser {
 public:
  TrackingResidual(std::vector<std::string> surfaces, double threshold_rad, int confirm)
      : targets_(std::move(surfaces)), threshold_rad_(threshold_rad), confirm_(confirm) {
    for (const auto& t : targets_) signals_.push_back(t + "_residual_rad");
    count_.assign(targets_.size(), 0);
  }
  const std::vector<std::string>& target_names() const override { return targets_; }
  const std::vector<std::string>& signal_names() const override { return signals_; }
  void step(const diagnosis::Observation& in, diagnosis::Verdict& out) override {
    out.fault_detected = false;
    out.isolated = -1;
    if (!in.has_commands || !in.has_deflections) return;
    for (std::size_t i = 0; i < targets_.size(); ++i) {
      const auto e = static_cast<Eigen::Index>(i);
      const double r = in.deflection_rad[e] - in.command_rad[e];
      out.signals[i] = r;
      count_[i] = std::abs(r) > threshold_rad_ ? count_[i] + 1 : 0;
      if (count_[i] > 0) out.fault_detected = true;
      if (count_[i] >= confirm_ && out.isolated < 0) out.isolated = static_cast<int>(i);
    }
  }

 private:
  std::vector<std::string> targets_, signals_;
  double threshold_rad_;
  int confirm_;
  std::vector<int> count_;
};

// Never diagnoses; adds a constant to one surface's command from a start time on.
class ConstantExcitation final : public diagnosis::Diagnoser {
 public:
  ConstantExcitation(std::vector<std::string> surfaces, int surface, double value_rad,
                     double start_s)
      : targets_(std::move(surfaces)),
        surface_(surface),
        value_rad_(value_rad),
        start_s_(start_s) {}
  const std::vector<std::string>& target_names() const override { return targets_; }
  const std::vector<std::string>& signal_names() const override { return signals_; }
  void step(const diagnosis::Observation& in, diagnosis::Verdict& out) override {
    out.excite_surface = in.t_s >= start_s_ ? surface_ : -1;
    out.excitation_rad = value_rad_;
  }

 private:
  std::vector<std::string> targets_, signals_;
  int surface_;
  double value_rad_, start_s_;
};

std::vector<std::string> surface_names(const config::Scenario& s) {
  std::vector<std::string> names;
  for (const auto& surface : s.aircraft.surfaces) names.push_back(surface.name);
  return names;
}

void register_test_kinds() {
  static const bool once = [] {
    config::register_diagnoser_kind(
        {"test_tracking_residual",
         "surface position against command",
         false,
         [](config::MapReader& p,
            const config::DiagnoserContext& c) -> std::unique_ptr<diagnosis::Diagnoser> {
           const double threshold = p.optional<double>("threshold_deg", 0.5, config::positive());
           const int confirm = p.optional<int>("confirm_steps", 3, config::at_least(1));
           p.finish();
           if (!c.trim) return nullptr;
           return std::make_unique<TrackingResidual>(surface_names(c.scenario),
                                                     threshold * kDegToRad, confirm);
         },
         {}});
    config::register_diagnoser_kind(
        {"test_constant_excitation",
         "adds a constant to one surface",
         true,
         [](config::MapReader& p,
            const config::DiagnoserContext& c) -> std::unique_ptr<diagnosis::Diagnoser> {
           const int surface = p.required<int>("surface", config::at_least(0));
           const double value = p.required<double>("value_deg");
           const double start = p.optional<double>("start_s", 0.0);
           p.finish();
           if (!c.trim) return nullptr;
           return std::make_unique<ConstantExcitation>(surface_names(c.scenario), surface,
                                                       value * kDegToRad, start);
         },
         {}});
    return true;
  }();
  (void)once;
}

using fdisim::testing::TempDir;

const std::string kAircraft = std::string(FDISIM_SOURCE_DIR) + "/deploy/aircraft/smac-fdi.yaml";

std::string scenario_text(const std::string& diagnosers, const std::string& faults = "[]",
                          const std::string& duration = "20") {
  return "name: diag-test\naircraft: " + kAircraft + "\nduration_s: " + duration +
         "\nbase_rate_hz: 200\nseed: 3\n"
         "components:\n  plant: {}\n  sensors: {noise: true}\n  autopilot: {}\n"
         "  recorder: {rate_divider: 4}\n"
         "faults: " +
         faults + "\ndiagnosers:\n" + diagnosers;
}

config::Scenario load(const TempDir& dir, const std::string& text) {
  register_test_kinds();
  return config::load_scenario(dir.write("s.yaml", text));
}

// Column `name` of a CSV written by the recorder, as numbers.
std::vector<double> csv_column(const std::string& file, const std::string& name) {
  std::ifstream in(file);
  REQUIRE(in);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream hs(line);
  for (std::string cell; std::getline(hs, cell, ',');) header.push_back(cell);
  const auto it = std::find(header.begin(), header.end(), name);
  REQUIRE(it != header.end());
  const auto col = static_cast<std::size_t>(it - header.begin());
  std::vector<double> values;
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::string cell;
    for (std::size_t i = 0; i <= col; ++i) std::getline(ls, cell, ',');
    values.push_back(std::stod(cell));
  }
  return values;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace

SCENARIO("a diagnoser in the scenario is run, recorded and scored") {
  const TempDir dir;
  const config::Scenario s = load(
      dir,
      scenario_text("  - {name: track, kind: test_tracking_residual, rate_hz: 50, params: "
                    "{threshold_deg: 1.0}}\n",
                    "[{surface: elevator1, kind: stuck, angle_deg: 2.0, start_s: 5, end_s: 12}]"));
  RunOptions options;
  options.record_dir = (dir.path / "run").string();
  std::filesystem::create_directories(options.record_dir);
  const RunResult r = run_in_process(s, options);

  REQUIRE(r.diagnosers.size() == 1);
  const record::FdiScorer& score = r.diagnosers[0].scorer;
  REQUIRE(score.scores().size() == 1);
  const record::FaultScore& f = score.scores()[0];
  REQUIRE(f.detection_delay_ns);
  CHECK(*f.detection_delay_ns <= 40'000'000);  // the first 50 Hz step at or after 5 s
  REQUIRE(f.isolation_delay_ns);
  CHECK(*f.isolation_delay_ns <= 80'000'000);  // three steps later
  CHECK(f.isolated_as == "elevator1");
  REQUIRE(f.removal_delay_ns);
  CHECK(*f.removal_delay_ns < 500'000'000);
  for (auto t : score.false_alarm_times_ns()) UNSCOPED_INFO("false alarm at " << t * 1e-9 << " s");
  CHECK(score.false_alarm_times_ns().empty());

  const std::vector<double> isolated =
      csv_column(options.record_dir + "/diagnosis_track.csv", "isolated");
  CHECK(isolated.size() == 1001);  // 50 Hz over 20 s, steps 0..4000
  const std::vector<double> residual =
      csv_column(options.record_dir + "/diagnosis_track.csv", "elevator1_residual_rad");
  CHECK(std::abs(residual.at(400)) > 1.0 * kDegToRad);  // t = 8 s, stuck
}

SCENARIO("a passive diagnoser leaves the flight bit-identical; an exciting one moves its surface") {
  const TempDir dir;
  auto run_to = [&](const std::string& diagnosers, const std::string& sub) {
    const config::Scenario s = load(dir, scenario_text(diagnosers));
    RunOptions options;
    options.record_dir = (dir.path / sub).string();
    std::filesystem::create_directories(options.record_dir);
    run_in_process(s, options);
    return options.record_dir;
  };
  const std::string none = run_to("  []\n", "none");
  const std::string passive =
      run_to("  - {name: track, kind: test_tracking_residual}\n", "passive");
  const std::string excited = run_to(
      "  - {name: exc, kind: test_constant_excitation, rate_hz: 50, params: "
      "{surface: 0, value_deg: 1.0, start_s: 5}}\n",
      "excited");
  CHECK(read_file(none + "/aircraft_state.csv") == read_file(passive + "/aircraft_state.csv"));
  CHECK(read_file(none + "/aircraft_state.csv") != read_file(excited + "/aircraft_state.csv"));

  // Steady state: the actuator follows command + excitation; the row at 15 s.
  const std::vector<double> position =
      csv_column(excited + "/surface_deflections.csv", "aileron1_rad");
  const std::vector<double> command =
      csv_column(excited + "/actuator_commands.csv", "aileron1_cmd_rad");
  const std::size_t row = 15 * 50;
  CHECK(std::abs(position.at(row) - command.at(row) - 1.0 * kDegToRad) < 0.05 * kDegToRad);
  CHECK(std::abs(position.at(200) - command.at(200)) < 0.05 * kDegToRad);  // 4 s: not yet
}

SCENARIO("the diagnosers section is checked with file, line and key") {
  const TempDir dir;
  register_test_kinds();
  auto error = [&](const std::string& diagnosers) {
    try {
      config::load_scenario(dir.write("bad.yaml", scenario_text(diagnosers)));
    } catch (const config::ConfigError& e) {
      return std::string(e.what());
    }
    FAIL("no error for: " << diagnosers);
    return std::string();
  };
  CHECK_THAT(error("  - {name: a, kind: no_such}\n"),
             Catch::Contains("unknown diagnoser kind 'no_such' (known kinds:") &&
                 Catch::Contains("test_tracking_residual") && Catch::Contains(":13:"));
  CHECK_THAT(error("  - {name: a, kind: test_tracking_residual}\n  - {name: a, kind: "
                   "test_tracking_residual}\n"),
             Catch::Contains("duplicate diagnoser name 'a'") && Catch::Contains(":14:"));
  CHECK_THAT(error("  - {name: plant, kind: test_tracking_residual}\n"),
             Catch::Contains("is taken by a component"));
  CHECK_THAT(error("  - {name: my-scheme, kind: test_tracking_residual}\n"),
             Catch::Contains("diagnoser name 'my-scheme': letters, digits or '_' only") &&
                 Catch::Contains(":13:"));
  CHECK_THAT(error("  - {name: a, kind: test_tracking_residual, rate_hz: 30}\n"),
             Catch::Contains("divides base_rate_hz (200)"));
  CHECK_THAT(error("  - {name: a, kind: test_tracking_residual, params: {threshold: 1}}\n"),
             Catch::Contains("unknown key 'threshold'") && Catch::Contains("threshold_deg"));
  CHECK_THAT(error("  - {name: a, kind: test_tracking_residual, params: {threshold_deg: -1}}\n"),
             Catch::Contains("threshold_deg"));
}

SCENARIO("the resolved scenario keeps its diagnosers and its run id") {
  const TempDir dir;
  const config::Scenario s = load(
      dir, scenario_text("  - {name: exc, kind: test_constant_excitation, rate_hz: 100, params: "
                         "{surface: 1, value_deg: 0.5}}\n"));
  const std::string text = config::to_yaml(s);
  const config::Scenario again = config::load_scenario(dir.write("resolved.yaml", text));
  REQUIRE(again.diagnosers.size() == 1);
  CHECK(again.diagnosers[0].rate_divider == 2);
  CHECK(again.diagnosers[0].kind == "test_constant_excitation");
  CHECK(config::to_yaml(again) == text);
}
