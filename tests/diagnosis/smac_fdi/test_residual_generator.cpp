// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "diagnosis/smac_fdi/residual_generator.h"
#include "tests/support/smac_aircraft.h"

using namespace fdisim;
using diagnosis::smac_fdi::ResidualGenerator;

namespace {

// A one-axis aircraft that can be stepped by hand: equal principal inertias (no gyroscopic
// coupling), only a dimensional roll-damping term C_l,p and aileron1's dCl.
constexpr double kJ = 3.0, kClp = -0.02, kdCl = 0.05, kV = 20.0, kFactor = 0.75;

ResidualGenerator::Params hand_params() {
  ResidualGenerator::Params p;
  model::AircraftParams a = testing::smac_aircraft();
  a.inertia_B_kgm2 = kJ * Eigen::Matrix3d::Identity();
  a.CX = a.CY = a.CZ = a.Cl = a.Cm = a.Cn = model::CoefficientTerms{};
  a.Cl.p = kClp;
  for (model::SurfaceParams& s : a.surfaces) s.dCl = s.dCm = s.dCn = 0.0;
  a.surfaces[0].dCl = kdCl;
  p.model.aircraft = a;
  p.model.torque_factor = kFactor;
  p.dt_s = 0.02;
  return p;
}

}  // namespace

SCENARIO("The EKF's first two steps match a hand computation (Sec. 3.1.1)") {
  ResidualGenerator rg(hand_params());
  const auto& A = rg.params().model.aircraft;
  const double Ts = 0.02;
  const double k = kFactor * 0.5 * A.air_density_kgpm3 * kV * kV * A.wing_area_m2 * A.span_m / kJ;
  ResidualGenerator::Input in;
  in.air = {kV, 0.0, 0.0};
  in.deflection_cmd_rad = model::SurfaceVector::Zero(5);
  in.deflection_cmd_rad[0] = 0.1;
  in.gyro_B_radps = Eigen::Vector3d(0.5, -0.2, 0.1);

  // Step 0: x- = 0, Sigma- = I, Rv = 0.1: L = 1/1.1, residual = y.
  const auto o1 = rg.step(in);
  CHECK((o1.residual_radps - in.gyro_B_radps).norm() == 0.0);
  const Eigen::Vector3d x_upd = in.gyro_B_radps / 1.1;
  CHECK((o1.estimate_radps - x_upd).norm() < 1e-15);
  const double P_upd = 1.0 - 1.0 / 1.1;  // (1 - L) * 1
  const double F00 = k * kClp;
  CHECK(rg.state().F(0, 0) == Approx(F00).epsilon(1e-12));
  CHECK(rg.state().F.cwiseAbs().sum() == Approx(std::abs(F00)).epsilon(1e-12));
  // Eq. (4) diagonal: w^2 Ts (1 + F Ts + F^2 Ts^2 / 3), w^2 = 2.
  const double Rw00 = 2.0 * Ts * (1.0 + F00 * Ts + F00 * F00 * Ts * Ts / 3.0);
  const double P00 = (1.0 + F00 * Ts) * (1.0 + F00 * Ts) * P_upd + Rw00;
  const double P11 = P_upd + 2.0 * Ts;
  CHECK(rg.state().P_pred(0, 0) == Approx(P00).epsilon(1e-12));
  CHECK(rg.state().P_pred(1, 1) == Approx(P11).epsilon(1e-12));
  CHECK(std::abs(rg.state().P_pred(0, 1)) < 1e-15);
  // Eq. (1), Euler: p- = p+ + Ts k (C_lp p+ + dCl delta).
  const double p_pred = x_upd.x() + Ts * k * (kClp * x_upd.x() + kdCl * 0.1);
  CHECK(rg.state().x_pred.x() == Approx(p_pred).epsilon(1e-12));
  CHECK(rg.state().x_pred.y() == Approx(x_upd.y()).epsilon(1e-12));

  // Step 1: residual = y - x-, gain P00 / (P00 + 0.1).
  in.gyro_B_radps = Eigen::Vector3d(0.45, -0.1, 0.0);
  const auto o2 = rg.step(in);
  CHECK(o2.residual_radps.x() == Approx(0.45 - p_pred).epsilon(1e-12));
  CHECK(rg.state().gain(0, 0) == Approx(P00 / (P00 + 0.1)).epsilon(1e-12));
  CHECK(rg.state().gain(1, 1) == Approx(P11 / (P11 + 0.1)).epsilon(1e-12));
  CHECK(o2.estimate_radps.x() ==
        Approx(p_pred + P00 / (P00 + 0.1) * (0.45 - p_pred)).epsilon(1e-12));
}

SCENARIO("The residual is the innovation y - x(k|k-1); bad input is reported, not used") {
  ResidualGenerator::Params p;
  p.model.aircraft = testing::smac_aircraft();
  p.model.torque_factor = 1.0;
  ResidualGenerator rg(p);
  ResidualGenerator::Input in;
  in.air = {30.0, 0.0, 0.0};
  in.deflection_cmd_rad = model::SurfaceVector::Zero(5);
  // Level, no rates: the Cm constant and alpha terms are left; hold the state steady by
  // measuring what the model predicts, then a true roll acceleration it does not know.
  for (int i = 0; i < 200; ++i) {
    in.gyro_B_radps = rg.state().x_pred;
    const auto o = rg.step(in);
    CHECK(o.residual_radps.norm() < 1e-12);
  }
  WHEN("a non-finite input arrives") {
    const Eigen::Vector3d x = rg.state().x_pred;
    in.air.beta_rad = std::numeric_limits<double>::quiet_NaN();
    const auto o = rg.step(in);
    THEN("it is reported and the filter holds") {
      CHECK_FALSE(o.valid);
      CHECK(rg.state().x_pred == x);
      CHECK(rg.state().rejected_steps == 1);
    }
  }
}

SCENARIO("Bad filter parameters are refused") {
  ResidualGenerator::Params p = hand_params();
  p.Rv_diag = Eigen::Vector3d(0.1, 0.0, 0.1);
  CHECK_THROWS_WITH(ResidualGenerator(p), Catch::Contains("Rv_diag"));
  p = hand_params();
  p.dt_s = 0.0;
  CHECK_THROWS_WITH(ResidualGenerator(p), Catch::Contains("dt_s"));
}

SCENARIO("The model's sideslip from the lateral specific force (beta_from_accel)") {
  ResidualGenerator::Params p;
  p.model.aircraft = testing::smac_aircraft();
  p.beta_from_accel = true;
  ResidualGenerator rg(p);
  const model::AircraftParams& A = p.model.aircraft;
  const double V = 30.0, beta = 0.02;
  ResidualGenerator::Input in;
  in.air = {V, 0.05, -0.3};  // the vane's beta is ignored
  in.deflection_cmd_rad = model::SurfaceVector::Zero(static_cast<int>(A.surfaces.size()));
  // What the plant's side force gives: a_y = qbar S C_Ybeta beta / m (C_Y of Table A1).
  in.accel_B_mps2.y() =
      0.5 * A.air_density_kgpm3 * V * V * A.wing_area_m2 * A.CY.beta * beta / A.mass_kg;
  rg.step(in);
  CHECK(rg.state().air_filtered.beta_rad == Approx(beta).epsilon(1e-12));
  CHECK(rg.state().air_filtered.alpha_rad == 0.05);
  GIVEN("an aircraft without C_Ybeta") {
    p.model.aircraft.CY.beta = 0.0;
    CHECK_THROWS_AS(ResidualGenerator(p), std::invalid_argument);
  }
}
