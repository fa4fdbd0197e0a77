// SPDX-License-Identifier: MIT
// The simulator adapter of the banks: how an Observation becomes u and y.
#include <catch2/catch.hpp>

#include <cmath>

#include "diagnosis/mmae/mmae_diagnoser.h"

using namespace fdisim::diagnosis;

TEST_CASE("mmae adapter: u is the command plus the test input, y the listed sensors", "[mmae]") {
  MmaeObservationMap map;
  map.input_surface = {1, 0, -1};  // surface 1, surface 0, throttle
  map.output_channel = {3, MmaeObservationMap::kRedundant + 1, 0};  // p, 2nd redundant, airspeed
  map.test_inputs.push_back({0, 0.1, 2.0, 1.0});                    // on surface 0 from 1 s
  Observation in;
  in.t_s = 1.5;
  in.has_commands = true;
  in.command_rad = fdisim::model::SurfaceVector::Zero(2);
  in.command_rad[0] = 0.01;
  in.command_rad[1] = -0.02;
  in.throttle_cmd = 0.3;
  in.gyro_B_radps = Eigen::Vector3d(0.4, 0.5, 0.6);
  in.redundant_count = 2;
  in.redundant = {7.0, 8.0};
  in.airspeed_mps = 38.0;
  Eigen::VectorXd u, y;
  REQUIRE(mmae_input_output(in, map, u, y));
  CHECK(u(0) == -0.02);
  CHECK(u(1) == Approx(0.01 + 0.1 * std::sin(2.0 * 0.5)));
  CHECK(u(2) == 0.3);
  CHECK(y(0) == 0.4);
  CHECK(y(1) == 8.0);
  CHECK(y(2) == 38.0);
  in.t_s = 0.5;  // before the test input starts
  REQUIRE(mmae_input_output(in, map, u, y));
  CHECK(u(1) == 0.01);
  in.has_commands = false;
  CHECK_FALSE(mmae_input_output(in, map, u, y));
  // Open loop (no autopilot, Rupp Sec. 3.5): the plant holds its trim commands, plus the test
  // inputs.
  map.held_input = {0.001, 0.002, 0.25};
  in.t_s = 1.5;
  REQUIRE(mmae_input_output(in, map, u, y));
  CHECK(u(0) == 0.001);
  CHECK(u(1) == Approx(0.002 + 0.1 * std::sin(2.0 * 0.5)));
  CHECK(u(2) == 0.25);
  CHECK(y(0) == 0.4);
}

TEST_CASE("mmae adapter: single hypotheses map to targets, others to none", "[mmae]") {
  std::vector<Hypothesis> h = hypothesis_list({2, 4}, {1}, true);
  // model inputs 0..4, outputs 0..1: actuators 2, 4 are targets 0, 1; sensor 1 is target 2.
  const std::vector<int> t = hypothesis_targets(h, {-1, -1, 0, -1, 1}, {-1, 2});
  REQUIRE(t.size() == h.size());
  for (std::size_t i = 0; i < h.size(); ++i) {
    if (h[i].order() != 1) {
      CHECK(t[i] == -1);
    } else if (!h[i].failed_actuators.empty()) {
      CHECK(t[i] == (h[i].failed_actuators[0] == 2 ? 0 : 1));
    } else {
      CHECK(t[i] == 2);
    }
  }
}
