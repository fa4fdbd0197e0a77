// SPDX-License-Identifier: MIT
// The wind in the plant: air data through v_air = v - R_BN wind (SFDI Eq. 1), turbulence
// rates in the damping terms, the sample held over the step from the state at t_{k-1}.
#include <catch2/catch.hpp>

#include <cmath>

#include "numerics/random.h"
#include "plant/aircraft_plant.h"
#include "plant_test_util.h"

using namespace fdisim::plant;
using namespace fdisim::model;
using namespace fdisim::numerics;

namespace {

WindParams dryden_wind(const AircraftPlant::Params& p, std::uint64_t seed) {
  WindParams w;
  w.dt_ns = p.dt_ns;
  w.seed = seed;
  w.dryden.enabled = true;
  w.dryden.wind_speed_20ft_mps = 15.4;
  w.dryden.wingspan_m = p.aircraft.span_m;
  return w;
}

}  // namespace

TEST_CASE("Turbulence rates enter the damping terms as omega - omega_g", "[plant][wind]") {
  const AircraftModel model(test::smac_aircraft());
  const AircraftPlant::Params p = test::trimmed_smac_plant();
  ControlState u;
  u.deflection_rad = p.initial_deflection_rad;
  u.throttle = p.initial_throttle;
  RigidBodyState x = p.initial_state;
  const AirData air = model.air_data(x, Eigen::Vector3d::Zero());
  const ForcesMoments still = model.forces_moments(x, u, air);
  // Rotating with the air mass (omega = omega_g): no damping, as in still air at rest.
  x.omega_B_radps = Eigen::Vector3d(0.3, -0.2, 0.1);
  const ForcesMoments with_air = model.forces_moments(x, u, air, x.omega_B_radps);
  CHECK(with_air.moment_B_Nm.isApprox(still.moment_B_Nm, 1e-12));
  CHECK(with_air.aero_force_B_N.isApprox(still.aero_force_B_N, 1e-12));
  const ForcesMoments rotating = model.forces_moments(x, u, air);
  CHECK_FALSE(rotating.moment_B_Nm.isApprox(still.moment_B_Nm, 1e-6));
  // The default argument is exactly zero: existing callers are bit-identical.
  CHECK(model.forces_moments(x, u, air, Eigen::Vector3d::Zero()).moment_B_Nm ==
        rotating.moment_B_Nm);
}

TEST_CASE("Without a wind model the plant is as in still air and draws nothing", "[plant][wind]") {
  const AircraftPlant::Params p = test::trimmed_smac_plant();
  AircraftPlant::Params calm = p;
  calm.wind = WindParams{};
  calm.wind->dt_ns = p.dt_ns;  // a wind model with everything zero
  AircraftPlant a(p), b(calm);
  const AircraftPlant::Input in = test::hold_initial(p);
  for (int k = 1; k <= 200; ++k) {
    const RigidBodyState& xa = a.step(k, in).state;
    const RigidBodyState& xb = b.step(k, in).state;
    REQUIRE(test::stacked(xa) == test::stacked(xb));
  }
  CHECK(a.initial_output().wind.wind_N_mps == Eigen::Vector3d::Zero());
}

TEST_CASE("A constant wind shifts the air data; the wind sample is recorded per step",
          "[plant][wind]") {
  AircraftPlant::Params p = test::trimmed_smac_plant();
  p.wind = WindParams{};
  p.wind->dt_ns = p.dt_ns;
  p.wind->constant_N_mps = Eigen::Vector3d(-5.0, 0.0, 0.0);  // 5 m/s headwind (heading north)
  AircraftPlant plant(p);
  const AircraftPlant::Output& out0 = plant.initial_output();
  CHECK(out0.air.airspeed_mps == Approx(35.0).epsilon(1e-9));  // SFDI Eq. 1
  CHECK(out0.wind.wind_N_mps == p.wind->constant_N_mps);
  const AircraftPlant::Output& out1 = plant.step(1, test::hold_initial(p));
  CHECK(out1.wind.step == 1);
  CHECK(out1.wind.wind_N_mps == p.wind->constant_N_mps);
}

TEST_CASE("Dryden turbulence moves the aircraft, from its own seed, reproducibly",
          "[plant][wind]") {
  const AircraftPlant::Params base = test::trimmed_smac_plant();
  AircraftPlant::Params p = base;
  p.wind = dryden_wind(p, derive_seed(1, "wind"));
  AircraftPlant a(p), b(p), still(base);
  AircraftPlant::Params other = base;
  other.wind = dryden_wind(base, derive_seed(2, "wind"));
  AircraftPlant c(other);
  const AircraftPlant::Input in = test::hold_initial(base);
  double max_rate_diff = 0.0;
  bool same_ab = true, same_ac = true;
  for (int k = 1; k <= 400; ++k) {
    const AircraftPlant::Output& oa = a.step(k, in);
    const AircraftPlant::Output& ob = b.step(k, in);
    const AircraftPlant::Output& oc = c.step(k, in);
    const AircraftPlant::Output& os = still.step(k, in);
    same_ab = same_ab && test::stacked(oa.state) == test::stacked(ob.state);
    same_ac = same_ac && test::stacked(oa.state) == test::stacked(oc.state);
    max_rate_diff =
        std::max(max_rate_diff, (oa.state.omega_B_radps - os.state.omega_B_radps).norm());
    // The wind of step k comes from the state at t_{k-1}: its airspeed is held in the sample
    // and the air data of output k use that very sample.
    CHECK(oa.wind.step == k);
    CHECK(oa.air.airspeed_mps == a.model().air_data(oa.state, oa.wind.wind_N_mps).airspeed_mps);
  }
  CHECK(same_ab);
  CHECK_FALSE(same_ac);
  CHECK(max_rate_diff > 1e-3);  // turbulence disturbs the rates
}

TEST_CASE("The plant refuses a wind model on another base step", "[plant][wind]") {
  AircraftPlant::Params p = test::trimmed_smac_plant();
  p.wind = WindParams{};
  p.wind->dt_ns = p.dt_ns * 2;
  CHECK_THROWS_WITH(AircraftPlant(p), Catch::Contains("plant.wind.dt_ns must be equal to dt_ns"));
}
