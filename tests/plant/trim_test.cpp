// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <cmath>

#include "model/trim.h"
#include "smac_aircraft.h"

using namespace fdisim::plant;
using namespace fdisim::model;
using namespace fdisim::numerics;
using fdisim::plant::test::kDegToRad;

SCENARIO("Straight-and-level trim of the SMAC aircraft", "[plant][trim]") {
  GIVEN("the SMAC aircraft, 30 m/s at 100 m, heading 60 deg") {
    const AircraftModel model(test::smac_aircraft());
    TrimRequest request;
    request.airspeed_mps = 30.0;
    request.altitude_m = 100.0;
    request.heading_rad = 60.0 * kDegToRad;

    WHEN("it is trimmed") {
      const TrimPoint trim = trim_straight_and_level(model, request);
      const RigidBodyDerivative d =
          model.derivative(trim.state, ControlState{trim.deflection_rad, trim.throttle, {}},
                           Eigen::Vector3d::Zero());

      THEN("all six body accelerations vanish") {
        for (int i = 0; i < 3; ++i) {
          CHECK(std::abs(d.velocity_B_mps2[i]) < 1e-6);
          CHECK(std::abs(d.omega_B_radps2[i]) < 1e-6);
        }
        CHECK(trim.residual_norm < 1e-9);
      }
      THEN("alpha, elevator and throttle are plausible for a 25 kg aircraft") {
        CHECK(trim.alpha_rad > 4.0 * kDegToRad);
        CHECK(trim.alpha_rad < 5.0 * kDegToRad);
        CHECK(trim.deflection_rad[2] == trim.deflection_rad[3]);  // symmetric elevator
        CHECK(trim.deflection_rad[2] < -1.0 * kDegToRad);
        CHECK(trim.deflection_rad[2] > -2.0 * kDegToRad);
        CHECK(trim.throttle > 0.35);
        CHECK(trim.throttle < 0.5);
        CHECK(std::abs(trim.deflection_rad[0]) < 1e-9);  // symmetric aircraft: no aileron
        CHECK(trim.deflection_rad[0] == -trim.deflection_rad[1]);
        CHECK(std::abs(trim.deflection_rad[4]) < 1e-9);
      }
      THEN("the state is level at the requested airspeed, altitude and heading") {
        const Eigen::Vector3d euler = euler_321_rad(trim.state.q_NB);
        CHECK(euler.x() == Approx(0.0).margin(1e-12));
        CHECK(euler.y() == Approx(trim.alpha_rad));
        CHECK(euler.z() == Approx(60.0 * kDegToRad));
        CHECK(trim.state.velocity_B_mps.norm() == Approx(30.0));
        CHECK(trim.state.position_N_m.z() == -100.0);
        const Eigen::Vector3d v_N = trim.state.q_NB * trim.state.velocity_B_mps;
        CHECK(v_N.z() == Approx(0.0).margin(1e-12));  // flight path angle 0
      }
    }
  }

  GIVEN("an airspeed so low that the thrust needed exceeds the maximum") {
    const AircraftModel model(test::smac_aircraft());
    TrimRequest request;
    request.airspeed_mps = 10.0;
    THEN("trim throws and says that the throttle is out of range") {
      CHECK_THROWS_AS(trim_straight_and_level(model, request), std::runtime_error);
      CHECK_THROWS_WITH(trim_straight_and_level(model, request),
                        Catch::Contains("throttle") && Catch::Contains("outside [0, 1]"));
    }
  }

  GIVEN("an elevator too weak to balance the pitching moment") {
    AircraftParams a = test::smac_aircraft();
    a.surfaces[2].dCm = a.surfaces[3].dCm = 0.01;
    const AircraftModel model(a);
    THEN("trim throws naming the surface beyond its limits") {
      CHECK_THROWS_WITH(trim_straight_and_level(model, TrimRequest{}),
                        Catch::Contains("elevator1") && Catch::Contains("outside"));
    }
  }

  GIVEN("a non-positive airspeed") {
    const AircraftModel model(test::smac_aircraft());
    TrimRequest request;
    request.airspeed_mps = 0.0;
    THEN("trim rejects the request") {
      CHECK_THROWS_AS(trim_straight_and_level(model, request), std::invalid_argument);
    }
  }
}
