// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <cmath>

#include "plant/aircraft_plant.h"
#include "plant_test_util.h"
#include "smac_aircraft.h"

using namespace fdisim::plant;
using namespace fdisim::model;
using namespace fdisim::numerics;
using fdisim::plant::test::kDegToRad;

namespace {

/// The SMAC airframe (full inertia, Ixz = 0.5) with every aerodynamic coefficient, the thrust
/// and gravity set to zero: nothing applies a force or moment.
AircraftParams torque_free_aircraft() {
  AircraftParams a = test::smac_aircraft();
  a.CX = a.CY = a.CZ = a.Cl = a.Cm = a.Cn = CoefficientTerms{};
  for (SurfaceParams& s : a.surfaces) s.dCX = s.dCY = s.dCZ = s.dCl = s.dCm = s.dCn = 0.0;
  a.gravity_mps2 = 0.0;
  a.thrust.max_thrust_N = 0.0;
  return a;
}

AircraftPlant::Params free_body_plant(const AircraftParams& aircraft) {
  AircraftPlant::Params p;
  p.aircraft = aircraft;
  p.initial_state.velocity_B_mps = Eigen::Vector3d(20.0, 1.0, -2.0);
  p.initial_state.q_NB = quaternion_from_euler_321(0.3, -0.2, 1.0);
  p.initial_state.omega_B_radps = Eigen::Vector3d(0.2, 1.0, 0.3);  // near the intermediate axis
  p.initial_deflection_rad = SurfaceVector::Zero(static_cast<int>(aircraft.surfaces.size()));
  return p;
}

Eigen::Vector3d angular_momentum_N(const AircraftParams& a, const RigidBodyState& x) {
  return x.q_NB * (a.inertia_B_kgm2 * x.omega_B_radps);
}

double rotational_energy(const AircraftParams& a, const RigidBodyState& x) {
  return 0.5 * x.omega_B_radps.dot(a.inertia_B_kgm2 * x.omega_B_radps);
}

}  // namespace

SCENARIO("A torque-free rigid body conserves angular momentum and energy", "[plant][rk4]") {
  GIVEN("the SMAC inertia with Ixz = 0.5, tumbling about all three axes, no forces") {
    const AircraftPlant::Params p = free_body_plant(torque_free_aircraft());
    REQUIRE(p.aircraft.inertia_B_kgm2(0, 2) == 0.5);
    AircraftPlant plant(p);
    const AircraftPlant::Input in = test::hold_initial(p);
    const Eigen::Vector3d H0 = angular_momentum_N(p.aircraft, p.initial_state);
    const double E0 = rotational_energy(p.aircraft, p.initial_state);

    WHEN("it is integrated for 100 s at 200 Hz with one RK4 substep") {
      double worst_H_rel = 0.0, worst_angle = 0.0, worst_E_rel = 0.0;
      Eigen::Vector3d omega_min = p.initial_state.omega_B_radps;
      Eigen::Vector3d omega_max = omega_min;
      for (std::int64_t k = 1; k <= 20000; ++k) {
        const RigidBodyState& x = plant.step(k, in).state;
        const Eigen::Vector3d H = angular_momentum_N(p.aircraft, x);
        worst_H_rel = std::max(worst_H_rel, std::abs(H.norm() - H0.norm()) / H0.norm());
        worst_angle = std::max(worst_angle, std::atan2(H.cross(H0).norm(), H.dot(H0)));
        worst_E_rel = std::max(worst_E_rel, std::abs(rotational_energy(p.aircraft, x) - E0) / E0);
        omega_min = omega_min.cwiseMin(x.omega_B_radps);
        omega_max = omega_max.cwiseMax(x.omega_B_radps);
      }
      THEN("the body rates really vary (the test is not trivially at rest)") {
        CHECK(((omega_max - omega_min).array() > 0.3).all());
      }
      THEN("|H|, the direction of H in N and the rotational energy hold to 1e-10") {
        CHECK(worst_H_rel < 1e-10);
        CHECK(worst_angle < 1e-10);
        CHECK(worst_E_rel < 1e-10);
      }
    }
  }
}

SCENARIO("RK4 error falls with the fourth power of the step", "[plant][rk4]") {
  GIVEN("the SMAC aircraft from trim with a fixed aileron and elevator offset") {
    AircraftPlant::Params p = test::trimmed_smac_plant();
    p.dt_ns = 40'000'000;  // long base step so the substep sizes stay in the asymptotic range
    p.initial_deflection_rad[0] -= 3.0 * kDegToRad;
    p.initial_deflection_rad[1] += 3.0 * kDegToRad;
    p.initial_deflection_rad[2] -= 2.0 * kDegToRad;
    p.initial_deflection_rad[3] -= 2.0 * kDegToRad;
    p.initial_state.omega_B_radps = Eigen::Vector3d(0.3, 0.1, -0.1);
    const AircraftPlant::Input in = test::hold_initial(p);  // controls stay fixed

    auto fly = [&](int substeps) {
      AircraftPlant::Params q = p;
      q.substeps = substeps;
      AircraftPlant plant(q);
      for (std::int64_t k = 1; k <= 50; ++k) plant.step(k, in);  // 2 s
      return test::stacked(plant.step(51, in).state);
    };

    WHEN("the same 2.04 s are flown with h = 10, 5, 2.5 ms and against h = 0.04 ms") {
      const auto reference = fly(1000);
      const double e1 = (fly(4) - reference).norm();
      const double e2 = (fly(8) - reference).norm();
      const double e4 = (fly(16) - reference).norm();
      THEN("each halving of h divides the error by about 16") {
        INFO("errors " << e1 << " " << e2 << " " << e4);
        CHECK(e1 > 1e-9);  // well above the reference's own error and round-off
        CHECK(e1 / e2 > 12.0);
        CHECK(e1 / e2 < 20.0);
        CHECK(e2 / e4 > 12.0);
        CHECK(e2 / e4 < 20.0);
      }
    }
  }
}

SCENARIO("Free fall: gravity acts along N-down and the accelerometer reads zero", "[plant]") {
  GIVEN("the airframe with no aerodynamics, gravity on, pitched and banked") {
    AircraftParams a = torque_free_aircraft();
    a.gravity_mps2 = 9.81;
    AircraftPlant::Params p = free_body_plant(a);
    p.initial_state.omega_B_radps.setZero();
    const Eigen::Vector3d v0_N = p.initial_state.q_NB * p.initial_state.velocity_B_mps;
    AircraftPlant plant(p);
    WHEN("it falls for 2 s") {
      const AircraftPlant::Input in = test::hold_initial(p);
      for (std::int64_t k = 1; k < 400; ++k) plant.step(k, in);
      const AircraftPlant::Output& out = plant.step(400, in);
      THEN("v_N gained g t downwards, position follows the parabola, specific force is 0") {
        const Eigen::Vector3d v_N = out.state.q_NB * out.state.velocity_B_mps;
        const Eigen::Vector3d expected_v = v0_N + Eigen::Vector3d(0.0, 0.0, 9.81 * 2.0);
        const Eigen::Vector3d expected_p = v0_N * 2.0 + Eigen::Vector3d(0.0, 0.0, 0.5 * 9.81 * 4.0);
        CHECK((v_N - expected_v).norm() < 1e-9);
        CHECK((out.state.position_N_m - expected_p).norm() < 1e-9);
        CHECK(out.specific_force_B_mps2.norm() == 0.0);
      }
    }
  }
}

SCENARIO("Trimmed flight stays trimmed in the plant", "[plant][trim]") {
  GIVEN("the SMAC aircraft at its 30 m/s trim, commands held at the trim values") {
    const AircraftPlant::Params p = test::trimmed_smac_plant();
    AircraftPlant plant(p);
    const AircraftPlant::Input in = test::hold_initial(p);
    WHEN("it flies 10 s") {
      for (std::int64_t k = 1; k < 2000; ++k) plant.step(k, in);
      const AircraftPlant::Output& out = plant.step(2000, in);
      THEN("airspeed, altitude and attitude are unchanged and it moved 300 m north") {
        CHECK(out.air.airspeed_mps == Approx(30.0).margin(1e-6));
        CHECK(out.state.position_N_m.z() == Approx(-100.0).margin(1e-5));
        CHECK(out.state.position_N_m.x() == Approx(300.0).margin(1e-5));
        CHECK((out.euler_rad - plant.initial_output().euler_rad).norm() < 1e-6);
      }
      THEN("the accelerometer reads the reaction to gravity: (g sin theta, 0, -g cos theta)") {
        const double theta = out.euler_rad.y();
        CHECK(out.specific_force_B_mps2.x() == Approx(9.81 * std::sin(theta)).margin(1e-6));
        CHECK(out.specific_force_B_mps2.y() == Approx(0.0).margin(1e-6));
        CHECK(out.specific_force_B_mps2.z() == Approx(-9.81 * std::cos(theta)).margin(1e-6));
      }
    }
  }
}

SCENARIO("3-2-1 Euler angles and quaternions convert both ways", "[plant]") {
  GIVEN("angles inside the ranges") {
    const double roll = 0.4, pitch = -0.7, yaw = 2.9;
    const Eigen::Quaterniond q = quaternion_from_euler_321(roll, pitch, yaw);
    THEN("the quaternion equals Rz(yaw) Ry(pitch) Rx(roll) and converts back") {
      const Eigen::Matrix3d R = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                                 Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                                    .toRotationMatrix();
      CHECK((q.toRotationMatrix() - R).norm() < 1e-14);
      CHECK((euler_321_rad(q) - Eigen::Vector3d(roll, pitch, yaw)).norm() < 1e-14);
    }
  }
  GIVEN("a heading of -180 deg, which atan2 returns as -pi") {
    const Eigen::Quaterniond q = quaternion_from_euler_321(0.0, 0.0, -test::kPi);
    THEN("yaw comes back as +pi: the range is (-pi, pi]") {
      CHECK(euler_321_rad(q).z() > 0.0);
      CHECK(euler_321_rad(q).z() == Approx(test::kPi));
    }
  }
}
