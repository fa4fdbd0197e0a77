// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <cmath>

#include "model/aircraft_model.h"
#include "smac_aircraft.h"

using namespace fdisim::plant;
using namespace fdisim::model;
using namespace fdisim::numerics;
using fdisim::plant::test::kDegToRad;

namespace {

RigidBodyState level_north(double u, double v, double w) {
  RigidBodyState x;
  x.velocity_B_mps = Eigen::Vector3d(u, v, w);
  return x;
}

ControlState neutral(const AircraftParams& a) {
  ControlState c;
  c.deflection_rad = SurfaceVector::Zero(static_cast<int>(a.surfaces.size()));
  return c;
}

}  // namespace

SCENARIO("Air data is taken relative to the wind", "[plant][model]") {
  const AircraftModel model(test::smac_aircraft());
  GIVEN("an aircraft flying north at 30 m/s, wings level") {
    const RigidBodyState x = level_north(30.0, 0.0, 0.0);
    THEN("a 5 m/s headwind (blowing south) raises the airspeed to 35 m/s") {
      const AirData air = model.air_data(x, Eigen::Vector3d(-5.0, 0.0, 0.0));
      CHECK(air.airspeed_mps == Approx(35.0));
      CHECK(air.dynamic_pressure_Pa == Approx(0.5 * 1.225 * 35.0 * 35.0));
      CHECK(air.beta_rad == 0.0);
    }
    THEN("wind blowing east makes the relative wind come from the left: beta < 0") {
      const AirData air = model.air_data(x, Eigen::Vector3d(0.0, 3.0, 0.0));
      CHECK(air.beta_rad == Approx(std::asin(-3.0 / std::sqrt(909.0))));
    }
    THEN("a 2 m/s updraft (wind N-up) gives alpha = atan(2/30)") {
      const AirData air = model.air_data(x, Eigen::Vector3d(0.0, 0.0, -2.0));
      CHECK(air.alpha_rad == Approx(std::atan2(2.0, 30.0)));
    }
  }
  GIVEN("an aircraft at rest in still air") {
    const AirData air = model.air_data(RigidBodyState{}, Eigen::Vector3d::Zero());
    THEN("air data is zero, not NaN") {
      CHECK(air.airspeed_mps == 0.0);
      CHECK(air.alpha_rad == 0.0);
      CHECK(air.beta_rad == 0.0);
    }
  }
}

SCENARIO("Body-axis aerodynamics follow SMAC-FDI Eq. (2)", "[plant][model]") {
  const AircraftParams a = test::smac_aircraft();
  const AircraftModel model(a);
  GIVEN("30 m/s at alpha 5 deg, rolling at 1 rad/s, aileron1 at +10 deg") {
    const double alpha = 5.0 * kDegToRad;
    RigidBodyState x = level_north(30.0 * std::cos(alpha), 0.0, 30.0 * std::sin(alpha));
    x.omega_B_radps = Eigen::Vector3d(1.0, 0.0, 0.0);
    ControlState u = neutral(a);
    u.deflection_rad[0] = 10.0 * kDegToRad;
    const AirData air = model.air_data(x, Eigen::Vector3d::Zero());
    const double qS = 0.5 * 1.225 * 900.0 * 1.8;
    WHEN("forces and moments are evaluated") {
      const ForcesMoments fm = model.forces_moments(x, u, air);
      THEN("Z = qbar S (C_Z1 + C_Zalpha alpha) and L = qbar S b (C_Lp~ b p / 2V + C_La1 da1)") {
        CHECK(fm.aero_force_B_N.z() == Approx(qS * (1.29e-2 - 3.25 * alpha)));
        CHECK(fm.aero_force_B_N.x() == Approx(qS * (-2.12e-2 - 2.66e-2 * alpha)));
        const double Cl = -1.92e-1 * 3.1 * 1.0 / 60.0 - 3.395e-2 * 10.0 * kDegToRad;
        CHECK(fm.moment_B_Nm.x() == Approx(qS * 3.1 * Cl));
        CHECK(fm.moment_B_Nm.y() ==
              Approx(qS * 0.58 * (2.08e-2 - 9.03e-2 * alpha + 0.389e-1 * 10.0 * kDegToRad)));
      }
    }
    WHEN("aileron1 has lost half its effectiveness") {
      ControlState half = u;
      half.effectiveness = SurfaceVector::Ones(5);
      half.effectiveness[0] = 0.5;
      ControlState none = u;
      none.deflection_rad[0] = 0.0;
      const double L_full = model.forces_moments(x, u, air).moment_B_Nm.x();
      const double L_half = model.forces_moments(x, half, air).moment_B_Nm.x();
      const double L_none = model.forces_moments(x, none, air).moment_B_Nm.x();
      THEN("its contribution to the rolling moment halves") {
        CHECK(L_half - L_none == Approx(0.5 * (L_full - L_none)));
      }
    }
  }
}

SCENARIO("Wind-axis force coefficients are drag, side force and lift", "[plant][model]") {
  GIVEN("an aircraft with wind-axis coefficients, at alpha 10 deg and beta 5 deg") {
    AircraftParams a = test::smac_aircraft();
    a.force_axes = ForceAxes::wind;
    a.CX = a.CY = a.CZ = CoefficientTerms{};
    const double alpha = 10.0 * kDegToRad, beta = 5.0 * kDegToRad;
    const Eigen::Vector3d v_air =
        30.0 * Eigen::Vector3d(std::cos(alpha) * std::cos(beta), std::sin(beta),
                               std::sin(alpha) * std::cos(beta));
    const RigidBodyState x = level_north(v_air.x(), v_air.y(), v_air.z());
    const double qS = 0.5 * 1.225 * 900.0 * 1.8;

    auto force = [&](double CD, double CY, double CL) {
      AircraftParams b = a;
      b.CX.constant = CD;
      b.CY.constant = CY;
      b.CZ.constant = CL;
      const AircraftModel model(b);
      return model.forces_moments(x, neutral(b), model.air_data(x, Eigen::Vector3d::Zero()))
          .aero_force_B_N;
    };
    THEN("drag opposes the relative wind") {
      const Eigen::Vector3d D = force(0.1, 0.0, 0.0);
      CHECK((D + qS * 0.1 * v_air.normalized()).norm() < 1e-9);
    }
    THEN("lift is perpendicular to the relative wind, in the body x-z plane, and upward") {
      const Eigen::Vector3d L = force(0.0, 0.0, 0.5);
      CHECK(L.norm() == Approx(qS * 0.5));
      CHECK(std::abs(L.dot(v_air)) < 1e-9);
      CHECK(L.y() == 0.0);
      CHECK(L.z() < 0.0);
      CHECK(L.x() > 0.0);  // tilted forward by alpha
    }
    THEN("side force is perpendicular to both, towards body +y") {
      const Eigen::Vector3d Y = force(0.0, 0.2, 0.0);
      const Eigen::Vector3d L = force(0.0, 0.0, 0.5);
      CHECK(Y.norm() == Approx(qS * 0.2));
      CHECK(std::abs(Y.dot(v_air)) < 1e-9);
      CHECK(std::abs(Y.dot(L)) < 1e-6);
      CHECK(Y.y() > 0.0);
    }
    THEN("at alpha = beta = 0 wind and body axes agree up to the signs of drag and lift") {
      const RigidBodyState x0 = level_north(30.0, 0.0, 0.0);
      AircraftParams b = a;
      b.CX.constant = 0.1;
      b.CY.constant = 0.2;
      b.CZ.constant = 0.5;
      const AircraftModel model(b);
      const Eigen::Vector3d F =
          model.forces_moments(x0, neutral(b), model.air_data(x0, Eigen::Vector3d::Zero()))
              .aero_force_B_N;
      CHECK((F - qS * Eigen::Vector3d(-0.1, 0.2, -0.5)).norm() < 1e-9);
    }
  }
}
