// SPDX-License-Identifier: MIT
// `model: thesis` of the mmae / emmae kinds: Rupp's A.8 filters on the simulator's aircraft.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <utility>

#include "config/config_error.h"
#include "config/diagnoser_kinds.h"
#include "config/diagnosers/mmae_setup.h"
#include "config/scenario.h"
#include "diagnosis/mmae/mmae_diagnoser.h"
#include "diagnosis/mmae/rupp_model.h"
#include "model/aircraft_model.h"
#include "model/linearize.h"
#include "model/trim.h"
#include "tests/support/scenario_files.h"

using namespace fdisim;

namespace {

const std::string kThesisLock = testing::scenario_file("emmae-thesis-aileron2-lock");

// The thesis scenario resolved (a short file on bases: the keys to edit are in the bases).
std::string resolved_text() { return config::to_yaml(config::load_scenario(kThesisLock)); }

model::TrimPoint trim_of(const config::Scenario& s) {
  return model::trim_straight_and_level(model::AircraftModel(s.aircraft), s.trim);
}

// The thesis scenario's resolved text with the first `from` replaced by `to` (for the refusals).
config::Scenario edited(const std::string& from, const std::string& to) {
  std::string text = resolved_text();
  const std::size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  text.replace(at, from.size(), to);
  return config::load_scenario_text(text, kThesisLock);
}

}  // namespace

TEST_CASE("model thesis: the A.8 matrices, A.9 scales, about the simulator's trim", "[mmae]") {
  const config::Scenario s = config::load_scenario(kThesisLock);
  const model::TrimPoint trim = trim_of(s);
  const auto d = config::make_diagnoser(s, s.diagnosers.at(0), trim);
  const auto* emmae = dynamic_cast<const diagnosis::EmmaeDiagnoser*>(d.get());
  REQUIRE(emmae != nullptr);
  const numerics::LinearModel& m = emmae->bank().params().model;
  const numerics::LinearModel a8 = diagnosis::rupp_a8_model();
  CHECK(m.A == a8.A);
  CHECK(m.B == a8.B);
  CHECK(m.C == a8.C);
  CHECK(emmae->bank().params().normalization.x_scale == diagnosis::rupp_a9_normalization().x_scale);
  CHECK(m.input_names ==
        std::vector<std::string>{"aileron", "aileron2", "elevator", "rudder", "rudder2", "thrust"});
  CHECK(m.output_names == std::vector<std::string>{"p", "p2", "q", "r", "r2", "u", "v", "w"});
  // The simulator's trim of rupp.yaml at 38.4 m/s against Rupp's set point (Eq. 3.33-3.34).
  CHECK(m.x_op(5) == Approx(a8.x_op(5)).epsilon(0.001));  // u 38.3988 m/s
  CHECK(m.x_op(7) == Approx(a8.x_op(7)).epsilon(0.02));   // w 1.08312 m/s
  CHECK(m.u_op(5) == Approx(s.aircraft.thrust.max_thrust_N * trim.throttle));
  CHECK(m.u_op(5) > 50.0);  // the drag at the set point; Rupp prints 50 N
  CHECK(m.u_op(5) < 65.0);
  CHECK(emmae->target_names() ==
        std::vector<std::string>{"aileron", "aileron2", "rudder", "rudder2", "p", "p2", "r", "r2"});
}

TEST_CASE("model thesis: A.8's rate rows agree with the simulator's linearisation", "[mmae]") {
  // rupp.yaml was rebuilt from A.7 (its header); the filters' matrices and the plant they run
  // on should agree where the coordinates are the same (rows p', q', r'; columns p q r u v w
  // and the surfaces).
  const config::Scenario s = config::load_scenario(kThesisLock);
  const model::TrimPoint trim = trim_of(s);
  const model::AircraftModel aircraft(s.aircraft);
  model::LinearizationOptions options;
  using model::EulerState;
  options.states = {EulerState::p, EulerState::q, EulerState::r,
                    EulerState::u, EulerState::v, EulerState::w};
  model::ControlState u0;
  u0.deflection_rad = trim.deflection_rad;
  u0.throttle = trim.throttle;
  const numerics::LinearModel lin = model::linearize(aircraft, trim.state, u0, options);
  const numerics::LinearModel a8 = diagnosis::rupp_a8_model();
  const int a8_col[6] = {0, 1, 2, 5, 6, 7};  // p q r u v w in A.8's states
  const std::vector<int> layout_surface = config::mmae_setup::thesis_layout(s).input_surface;
  for (int row = 0; row < 3; ++row) {
    for (int c = 0; c < 6; ++c) {
      INFO("row " << row << " col " << c);
      CHECK(lin.A(row, c) == Approx(a8.A(row, a8_col[c])).margin(0.02 * std::abs(a8.A(row, row))));
    }
    for (int j = 0; j < 5; ++j) {
      INFO("row " << row << " input " << j);
      CHECK(lin.B(row, layout_surface[static_cast<std::size_t>(j)]) ==
            Approx(a8.B(row, j)).margin(0.01 * 88.0302));
    }
  }
}

TEST_CASE("model thesis: u v w from the air data invert the plant's alpha and beta", "[mmae]") {
  diagnosis::MmaeObservationMap map;
  map.input_surface = {0, -1};
  map.held_input = {0.0, 0.0};
  map.throttle_gain = 250.0;
  using M = diagnosis::MmaeObservationMap;
  map.output_channel = {M::kBodyVelocity + 0, M::kBodyVelocity + 1, M::kBodyVelocity + 2};
  const Eigen::Vector3d v_B(38.2, -1.5, 2.1);
  diagnosis::Observation in;
  in.airspeed_mps = v_B.norm();
  in.alpha_rad = std::atan2(v_B.z(), v_B.x());
  in.beta_rad = std::asin(v_B.y() / v_B.norm());
  in.has_commands = true;
  in.throttle_cmd = 0.25;
  Eigen::VectorXd u, y;
  REQUIRE(diagnosis::mmae_input_output(in, map, u, y));
  CHECK(y(0) == Approx(v_B.x()));
  CHECK(y(1) == Approx(v_B.y()));
  CHECK(y(2) == Approx(v_B.z()));
  CHECK(u(1) == Approx(62.5));  // thrust [N] = throttle x max thrust
}

TEST_CASE("model thesis: refused without Rupp's set-up, naming what is missing", "[mmae]") {
  CHECK_THROWS_WITH(edited("{name: p2, channel: p,", "{name: p2, channel: q,"),
                    Catch::Contains("redundant sensor on channel p"));
  CHECK_THROWS_WITH(edited("sensors: [p, p2, r, r2]", "sensors: [p, p2, r, r2], outputs: [p]"),
                    Catch::Contains("'outputs' is fixed by model 'thesis'"));
  CHECK_THROWS_WITH(edited("sensors: [p, p2, r, r2]", "sensors: [p, airspeed]"),
                    Catch::Contains("sensor 'airspeed' is not an output of model 'thesis'"));
  CHECK_THROWS_WITH(edited("heading_deg: 0}", "heading_deg: 30}"),
                    Catch::Contains("heading_deg 0"));
}

TEST_CASE("rr_from_sensors: R_r of each output from the scenario's sensor noise", "[mmae]") {
  const config::Scenario s =
      edited("sensors: [p, p2, r, r2]", "sensors: [p, p2, r, r2], rr_from_sensors: true");
  const model::TrimPoint trim = trim_of(s);
  const auto d = config::make_diagnoser(s, s.diagnosers.at(0), trim);
  const auto* emmae = dynamic_cast<const diagnosis::EmmaeDiagnoser*>(d.get());
  REQUIRE(emmae != nullptr);
  const Eigen::VectorXd& rr = emmae->bank().params().rr_diag;
  REQUIRE(rr.size() == 8);  // p p2 q r r2 u v w
  const model::SensorNoise& n = s.sensors.sigma;
  CHECK(n.gyro_radps == Approx(0.02));  // the scenario's Rupp noise, variance 0.0004
  for (int i = 0; i < 5; ++i) CHECK(rr(i) == Approx(0.04));  // 0.0004 / 0.1^2
  CHECK(rr(5) == Approx(std::pow(n.airspeed_mps / 5.0, 2)));
  CHECK(rr(6) == Approx(std::pow(38.4 * n.beta_rad / 2.0, 2)));
  CHECK(rr(7) == Approx(std::pow(38.4 * n.alpha_rad / 1.0, 2)));
}

TEST_CASE("rr_from_sensors: refused without sensor noise", "[mmae]") {
  std::string text = resolved_text();
  for (const auto& [from, to] :
       {std::pair<std::string, std::string>{"noise: true", "noise: false"},
        {"sensors: [p, p2, r, r2]", "sensors: [p, p2, r, r2], rr_from_sensors: true"}}) {
    const std::size_t at = text.find(from);
    REQUIRE(at != std::string::npos);
    text.replace(at, from.size(), to);
  }
  CHECK_THROWS_WITH(config::load_scenario_text(text, kThesisLock),
                    Catch::Contains("rr_from_sensors needs sensor noise"));
}

TEST_CASE("emmae jump rule keys: read into every failure EKF, strict", "[mmae]") {
  const std::string from = "sensors: [p, p2, r, r2]";
  const config::Scenario s = edited(
      from, from + ", jump_window_steps: 5, jump_tail: 0.001, jump_qp: 10, qp_actuators: 1.0e-6");
  const auto d = config::make_diagnoser(s, s.diagnosers.at(0), trim_of(s));
  const auto* emmae = dynamic_cast<const diagnosis::EmmaeDiagnoser*>(d.get());
  REQUIRE(emmae != nullptr);
  const int hypotheses = static_cast<int>(emmae->bank().hypothesis_names().size());
  REQUIRE(hypotheses == 9);
  for (int k = 1; k < hypotheses; ++k) {
    const diagnosis::FailureEkf::Params& p = emmae->bank().ekf(k).params();
    CHECK(p.jump_window_steps == 5);
    CHECK(p.jump_tail == 0.001);
    CHECK(p.jump_qp == 10.0);
    // 8 outputs x 5 steps: the chi-square bound of 40 degrees of freedom, tail 0.001
    CHECK(emmae->bank().ekf(k).jump_bound() == Approx(73.402).epsilon(1e-4));
  }
  CHECK(emmae->bank().ekf(1).params().Qp == 1.0e-6);
  // Off by default (Rupp's EKF).
  const config::Scenario plain = config::load_scenario(kThesisLock);
  const auto d0 = config::make_diagnoser(plain, plain.diagnosers.at(0), trim_of(plain));
  const auto* e0 = dynamic_cast<const diagnosis::EmmaeDiagnoser*>(d0.get());
  REQUIRE(e0 != nullptr);
  CHECK(e0->bank().ekf(1).params().jump_window_steps == 0);
  CHECK(std::isinf(e0->bank().ekf(1).jump_bound()));
  for (const std::string bad : {"jump_tail: 1.0", "jump_tail: 0", "jump_window_steps: -1",
                                "jump_qp: 0", "jump_window: 5"}) {
    INFO(bad);
    CHECK_THROWS_WITH(edited(from, from + ", " + bad),
                      Catch::Contains(bad.substr(0, bad.find(':'))));
  }
}
