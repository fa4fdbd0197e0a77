// SPDX-License-Identifier: MIT
// Kind smac_fdi: strict params, defaults of smac_fdi_params(), the adapter's targets, signals
// and excitation (no whole run: those are test_smac_fdi_scenarios.cpp).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "config/config_error.h"
#include "config/diagnoser_kinds.h"
#include "config/scenario.h"
#include "diagnosis/smac_fdi/smac_fdi_diagnoser.h"
#include "model/aircraft_model.h"
#include "model/trim.h"
#include "smac_scenario_run.h"

using namespace fdisim;

namespace {

struct Paper {
  config::Scenario scenario = config::load_scenario(testing::smac_scenario_path("smac-fdi-paper"));
  model::TrimPoint trim =
      model::trim_straight_and_level(model::AircraftModel(scenario.aircraft), scenario.trim);

  std::unique_ptr<diagnosis::Diagnoser> make(const std::string& params_yaml) {
    config::DiagnoserSpec spec = scenario.diagnosers.at(0);
    spec.params_yaml = params_yaml;
    return config::make_diagnoser(scenario, spec, trim);
  }
};

}  // namespace

TEST_CASE("smac_fdi kind: the paper scenario's diagnoser is SMAC-FDI at 50 Hz") {
  Paper p;
  REQUIRE(p.scenario.diagnosers.size() == 1);
  CHECK(p.scenario.diagnosers[0].kind == "smac_fdi");
  CHECK(p.scenario.diagnosers[0].rate_divider == 4);
  const config::DiagnoserKind* kind = config::find_diagnoser_kind("smac_fdi");
  REQUIRE(kind != nullptr);
  CHECK(kind->excites);
  auto d = p.make("{preset: loop}");
  auto* smac = dynamic_cast<diagnosis::smac_fdi::SmacFdiDiagnoser*>(d.get());
  REQUIRE(smac != nullptr);
  const auto& params = smac->fdi().params();
  CHECK(params.dt_s == Approx(0.02));
  CHECK(params.residual.model.torque_factor == 0.75);
  CHECK(params.detector.gamma2_threshold_radps == 0.025);  // the paper's, with beta from a_y
  CHECK(params.residual.beta_from_accel);
  CHECK(params.detector.experimental.adaptive_gain == 0.0);
  CHECK(params.excitation.omega_radps == Approx(2.0 * M_PI));
  CHECK(params.health.channels[2].lambda_steps == 8);  // elevators: the framework's timing
  CHECK(params.health.channels[0].lambda_steps == 4);
  CHECK(params.excitation.amplitude_rad == Approx(2.0 * M_PI / 180.0));
  const std::vector<std::string> targets = {"aileron1", "aileron2", "elevator1", "elevator2",
                                            "rudder"};
  CHECK(d->target_names() == targets);
  CHECK(d->signal_names().size() <= 48);
  // Every signal the figure names exists (the lock-in's with health: lock_in only).
  const auto lock_in = p.make("{health: lock_in}");
  for (const auto& plot : kind->plots) {
    for (const auto& s : plot.signals) {
      INFO(s);
      const auto names = s.rfind("lockin_", 0) == 0 ? lock_in->signal_names() : d->signal_names();
      CHECK(std::find(names.begin(), names.end(), s) != names.end());
    }
  }
  CHECK(lock_in->signal_names().size() <= 48);
}

TEST_CASE("smac_fdi kind: the default preset is robust (issue 20)") {
  Paper p;
  auto d = p.make("{}");
  const auto& fp = dynamic_cast<diagnosis::smac_fdi::SmacFdiDiagnoser&>(*d).fdi().params();
  CHECK(fp.use_response);
  CHECK(fp.isolator.use_response);
  CHECK(fp.response_attitude);
  CHECK(fp.detector.normalized);
  CHECK(fp.detector.norm_threshold == 6.5);
  CHECK(fp.detector.arm_s == 2.0);
  CHECK(fp.residual.air_filter_hz == 0.0);
  CHECK(fp.excitation.amplitude_rad == Approx(4.0 * M_PI / 180.0));
  CHECK(fp.excitation.qbar_reference_mps == 30.0);
  const auto& names = d->signal_names();
  CHECK(std::find(names.begin(), names.end(), "response_rho") != names.end());
  CHECK(d->signal_names().size() <= 48);
  // health: lock_in takes the health test over; the response test is then off.
  auto l = p.make("{health: lock_in}");
  const auto& lp = dynamic_cast<diagnosis::smac_fdi::SmacFdiDiagnoser&>(*l).fdi().params();
  CHECK(lp.use_lock_in);
  CHECK_FALSE(lp.use_response);
  // The loop preset is the one the paper scenarios name: no response test.
  auto o = p.make("{preset: loop}");
  CHECK_FALSE(dynamic_cast<diagnosis::smac_fdi::SmacFdiDiagnoser&>(*o).fdi().params().use_response);
}

TEST_CASE("smac_fdi kind: params are read strictly and validated") {
  Paper p;
  CHECK_THROWS_AS(p.make("{torque_factr: 0.75}"), config::ConfigError);
  CHECK_THROWS_AS(p.make("{gamma2_threshold_radps: -1}"), config::ConfigError);
  CHECK_THROWS_AS(p.make("{axis_threshold_radps: [0.03, 0.03]}"), config::ConfigError);
  CHECK_THROWS_AS(p.make("{aileron: {lambda_step: 4}}"), config::ConfigError);
  CHECK_THROWS_AS(p.make("{beta_source: gps}"), config::ConfigError);
  // Removed options (docs/schemes/smac-fdi.md, "Experimental options") are unknown keys.
  CHECK_THROWS_WITH(p.make("{lp1_order: 2}"), Catch::Contains("unknown key 'lp1_order'"));
  CHECK_THROWS_WITH(p.make("{ahe_signal: group_equivalent}"),
                    Catch::Contains("unknown key 'ahe_signal'"));
  {
    auto v = p.make("{beta_source: vane}");
    const auto& vp = dynamic_cast<diagnosis::smac_fdi::SmacFdiDiagnoser&>(*v).fdi().params();
    CHECK_FALSE(vp.residual.beta_from_accel);
  }
  {
    auto v = p.make("{normalized: true, norm_average_s: 10, norm_learn_hz: 0.001}");
    const auto& vp = dynamic_cast<diagnosis::smac_fdi::SmacFdiDiagnoser&>(*v).fdi().params();
    CHECK(vp.detector.norm_average_s == 10.0);
    CHECK(vp.detector.norm_learn_hz == 0.001);
    auto none = p.make("{preset: loop}");
    CHECK(dynamic_cast<diagnosis::smac_fdi::SmacFdiDiagnoser&>(*none)
              .fdi()
              .params()
              .detector.norm_average_s == 0.0);  // default: the plain average
  }
  CHECK_THROWS_AS(p.make("{norm_average_s: -1}"), config::ConfigError);
  // Consistent only as a whole: a test shorter than its settle time is refused at load.
  CHECK_THROWS_AS(p.make("{test_s: 0.5, settle_s: 0.6}"), config::ConfigError);
  auto d = p.make(
      "{torque_factor: 1.0, experimental: {adaptive_threshold_gain: 2.5},"
      " rudder: {lambda_steps: 3}, axis_threshold_radps: [0.03, 0.2, 0.5]}");
  const auto& params = dynamic_cast<diagnosis::smac_fdi::SmacFdiDiagnoser&>(*d).fdi().params();
  CHECK(params.residual.model.torque_factor == 1.0);
  CHECK(params.detector.experimental.adaptive_gain == 2.5);
  CHECK(params.health.channels[4].lambda_steps == 3);
  CHECK(params.isolator.axis_threshold_radps.z() == 0.5);
}

TEST_CASE("smac_fdi kind: an experimental option written at the top level says where it went") {
  // The committed scenario with its experimental options written as before issue 18.
  const std::string path = testing::smac_scenario_path("smac-fdi-wind-adaptive");
  std::ifstream in(path);
  std::stringstream file;
  file << in.rdbuf();
  std::string text = file.str();
  const std::string now =
      "experimental: {adaptive_threshold_gain: 3.0, adaptive_threshold_hz: 0.05}";
  const std::size_t at = text.find(now);
  REQUIRE(at != std::string::npos);
  CHECK_NOTHROW(config::load_scenario_text(text, path));
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
  text.replace(at, now.size(), "adaptive_threshold_gain: 3.0, adaptive_threshold_hz: 0.05");
  CHECK_THROWS_WITH(
      config::load_scenario_text(text, path),
      Catch::Contains(path + ":" + std::to_string(line) + ":") &&
          Catch::Contains("params.adaptive_threshold_gain: key 'adaptive_threshold_gain' is "
                          "experimental now: write it under experimental:"));
  Paper p;
  CHECK_THROWS_WITH(p.make("{declare_needs_alarm: true}"),
                    Catch::Contains("key 'declare_needs_alarm' is experimental now"));
}

TEST_CASE("smac_fdi kind: a group's own excitation frequency, f_i3 and test_s (options)") {
  Paper p;
  auto d = p.make("{rudder: {excitation_frequency_hz: 2, ahe_f3_hz: 0.1, test_s: 3}}");
  const auto& g = dynamic_cast<diagnosis::smac_fdi::SmacFdiDiagnoser&>(*d).fdi().params();
  const double pi = 3.14159265358979323846;
  CHECK(g.excitation.omega_radps == 2.0 * pi);  // the others keep the paper's 1 Hz
  CHECK(g.excitation.surface_omega_radps == std::vector<double>{0.0, 0.0, 0.0, 0.0, 4.0 * pi});
  CHECK(g.health.channels[4].f3_hz == 0.1);
  CHECK(g.health.channels[0].f3_hz == 0.0);
  CHECK(g.isolator.surfaces[4].test_s == 3.0);
  CHECK(g.isolator.surfaces[2].test_s == 0.0);
  auto none = p.make("{}");  // default: the paper's single frequency
  CHECK(dynamic_cast<diagnosis::smac_fdi::SmacFdiDiagnoser&>(*none)
            .fdi()
            .params()
            .excitation.surface_omega_radps.empty());
  CHECK_THROWS_AS(p.make("{rudder: {test_s: 0.5}}"), config::ConfigError);  // < settle_s
  CHECK_THROWS_AS(p.make("{rudder: {excitation_frequency_hz: -1}}"), config::ConfigError);
  CHECK_THROWS_AS(p.make("{health: lock_in, rudder: {excitation_frequency_hz: 2}}"),
                  config::ConfigError);  // the lock-in takes one frequency
}

TEST_CASE("smac_fdi kind: a group's AHE detector (option), rectified by default") {
  using Detector = diagnosis::smac_fdi::ActuatorHealthEvaluator::Detector;
  Paper p;
  auto d = p.make("{rudder: {ahe_detector: coherent}}");
  const auto& g = dynamic_cast<diagnosis::smac_fdi::SmacFdiDiagnoser&>(*d).fdi().params();
  CHECK(g.health.channels[4].detector == Detector::coherent);
  for (int i = 0; i < 4; ++i)
    CHECK(g.health.channels[static_cast<std::size_t>(i)].detector == Detector::rectified);
  CHECK_THROWS_WITH(p.make("{rudder: {ahe_detector: lockin}}"),
                    Catch::Contains("ahe_detector") && Catch::Contains("coherent"));
}

TEST_CASE("smac_fdi adapter: trim commands before the autopilot's first, verdict and signals") {
  Paper p;
  auto d = p.make("{preset: loop}");
  diagnosis::Observation in;
  in.airspeed_mps = 30.0;
  in.alpha_rad = p.trim.alpha_rad;
  in.has_commands = false;
  diagnosis::Verdict out;
  out.signals.assign(d->signal_names().size(), -99.0);
  for (int k = 0; k < 50; ++k) {
    in.step = 4 * k;
    in.t_s = 0.02 * k;
    if (k > 0) {
      in.has_commands = true;
      in.command_rad = p.trim.deflection_rad;
    }
    d->step(in, out);
  }
  CHECK_FALSE(out.fault_detected);
  CHECK(out.isolated == -1);
  CHECK(out.excite_surface == -1);
  for (double v : out.signals) CHECK(std::isfinite(v));
  CHECK(std::count(out.signals.begin(), out.signals.end(), -99.0) == 0);
  const auto& names = d->signal_names();
  const auto at = [&](const std::string& n) {
    return out.signals[static_cast<std::size_t>(std::find(names.begin(), names.end(), n) -
                                                names.begin())];
  };
  CHECK(at("gamma2_threshold_radps") == 0.025);
  CHECK(at("lambda_threshold_rudder_rad") == 0.0135);
  CHECK(at("valid") == 1.0);
}

TEST_CASE("smac_fdi kind: health lock_in, its keys and signals") {
  Paper p;
  const auto paper = p.make("{}");
  CHECK_FALSE(dynamic_cast<diagnosis::smac_fdi::SmacFdiDiagnoser*>(paper.get())
                  ->fdi()
                  .params()
                  .use_lock_in);
  const auto names = paper->signal_names();
  CHECK(std::find(names.begin(), names.end(), "lockin_missing_fraction") == names.end());
  auto d = p.make(
      "{health: lock_in, excitation_frequency_hz: 2.5, lockin_min_blocks: 4, lockin_max_blocks: "
      "12, lockin_z: 2.5, lockin_failed_fraction: 0.4, lockin_settle_s: 0.3, lockin_test_s: 8, "
      "lockin_partner_ridge: 0.5}");
  const auto& fp = dynamic_cast<diagnosis::smac_fdi::SmacFdiDiagnoser*>(d.get())->fdi().params();
  CHECK(fp.use_lock_in);
  CHECK(fp.isolator.use_verdict);
  CHECK(fp.lock_in.omega_radps == Approx(2.0 * M_PI * 2.5));
  CHECK(fp.lock_in.min_blocks == 4);
  CHECK(fp.lock_in.max_blocks == 12);
  CHECK(fp.lock_in.z == 2.5);
  CHECK(fp.lock_in.failed_fraction == 0.4);
  CHECK(fp.lock_in.settle_s == 0.3);
  CHECK(fp.lock_in.partner_ridge == 0.5);
  CHECK(fp.isolator.verdict_test_s == 8.0);
  CHECK_FALSE(fp.isolator.experimental.declare_needs_alarm);  // default off
  {
    auto g = p.make(
        "{health: lock_in, excitation_frequency_hz: 2.5,"
        " experimental: {declare_needs_alarm: true}}");
    CHECK(dynamic_cast<diagnosis::smac_fdi::SmacFdiDiagnoser*>(g.get())
              ->fdi()
              .params()
              .isolator.experimental.declare_needs_alarm);
  }
  CHECK_THROWS_AS(p.make("{experimental: {declare_needs_alarm: 2}}"), config::ConfigError);
  const auto s = d->signal_names();
  for (const char* n : {"lockin_missing_fraction", "lockin_sigma", "lockin_blocks",
                        "lockin_verdict", "lockin_failed_fraction"}) {
    CHECK(std::find(s.begin(), s.end(), n) != s.end());
  }
  CHECK_THROWS_AS(p.make("{health: lockin}"), config::ConfigError);
  // 3 Hz is no whole number of 50 Hz steps per period: refused when the file is read.
  CHECK_THROWS_AS(p.make("{health: lock_in, excitation_frequency_hz: 3}"), config::ConfigError);
}
