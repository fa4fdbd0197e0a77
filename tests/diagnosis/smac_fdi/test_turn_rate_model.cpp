// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <cmath>

#include "diagnosis/smac_fdi/turn_rate_model.h"
#include "model/aircraft_model.h"
#include "tests/support/smac_aircraft.h"

using namespace fdisim;
using diagnosis::smac_fdi::AirInput;
using diagnosis::smac_fdi::TurnRateModel;

namespace {

TurnRateModel turn_rate_model_at(double factor) {
  TurnRateModel::Params p;
  p.aircraft = testing::smac_aircraft();
  p.torque_factor = factor;
  return TurnRateModel(p);
}

model::SurfaceVector deflections() {
  model::SurfaceVector d(5);
  d << 0.02, -0.01, -0.03, -0.025, 0.015;
  return d;
}

}  // namespace

SCENARIO("F(k) of Sec. 3.1.2 matches finite differences of the model (Eq. 1)") {
  const TurnRateModel m = turn_rate_model_at(0.75);
  const AirInput air{27.0, 0.07, -0.03};
  for (const Eigen::Vector3d& w : {Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(0.3, -0.2, 0.5),
                                   Eigen::Vector3d(-1.0, 0.7, -0.4)}) {
    const Eigen::Matrix3d F = m.jacobian(w, air);
    Eigen::Matrix3d F_fd;
    const double h = 1e-6;
    for (int j = 0; j < 3; ++j) {
      Eigen::Vector3d wp = w, wm = w;
      wp[j] += h;
      wm[j] -= h;
      F_fd.col(j) =
          (m.omega_dot(wp, air, deflections()) - m.omega_dot(wm, air, deflections())) / (2.0 * h);
    }
    CHECK((F - F_fd).cwiseAbs().maxCoeff() < 1e-6 * (1.0 + F.cwiseAbs().maxCoeff()));
  }
}

SCENARIO("F(k) reproduces the legible terms of the paper's list (Sec. 3.1.2)") {
  const TurnRateModel m = turn_rate_model_at(1.0);
  const auto& P = testing::smac_aircraft();
  const double Ixx = P.inertia_B_kgm2(0, 0), Iyy = P.inertia_B_kgm2(1, 1),
               Izz = P.inertia_B_kgm2(2, 2), Ixz = P.inertia_B_kgm2(0, 2);
  const double D1 = Ixx * Izz - Ixz * Ixz, N1 = Ixz * (Ixx - Iyy + Izz);
  const double S = P.wing_area_m2, b = P.span_m, c = P.chord_m, V = 30.0;
  const double qbar = 0.5 * P.air_density_kgpm3 * V * V;
  const double p = 0.2, q = -0.1, r = 0.3;
  const Eigen::Matrix3d F = m.jacobian(Eigen::Vector3d(p, q, r), AirInput{V, 0.05, 0.0});
  const double A11qbar =
      Izz * S * b * b * P.Cl.p_hat / (2.0 * D1 * V) -
      Ixz * S * b * b * P.Cn.p_hat / (2.0 * D1 * V);  // (I^-1)_13 = -Ixz/D1; C_Np~ = 0
  CHECK(F(0, 0) == Approx(A11qbar * qbar + (-N1 / D1) * q).epsilon(1e-12));
  CHECK(F(1, 0) == Approx(2.0 * Ixz / Iyy * p + (Izz - Ixx) / Iyy * r).epsilon(1e-12));
  CHECK(F(1, 1) == Approx(S * c * c * P.Cm.q_hat / (2.0 * V * Iyy) * qbar).epsilon(1e-12));
  CHECK(F(1, 2) == Approx((Izz - Ixx) / Iyy * p - 2.0 * Ixz / Iyy * r).epsilon(1e-12));
  CHECK(F(2, 2) ==
        Approx(S * b * b * (Ixx * P.Cn.r_hat - Ixz * P.Cl.r_hat) / (2.0 * D1 * V) * qbar +
               (N1 / D1) * q)
            .epsilon(1e-12));
}

SCENARIO("With torque factor 1 the model is the plant's rotational dynamics") {
  const model::AircraftModel plant_model(testing::smac_aircraft());
  const TurnRateModel m = turn_rate_model_at(1.0);
  model::RigidBodyState x;
  x.velocity_B_mps = Eigen::Vector3d(29.0, 1.5, 2.2);
  x.omega_B_radps = Eigen::Vector3d(0.1, -0.05, 0.2);
  model::ControlState u;
  u.deflection_rad = deflections();
  const model::AirData air = plant_model.air_data(x, Eigen::Vector3d::Zero());
  const Eigen::Vector3d expected =
      plant_model.derivative(x, u, Eigen::Vector3d::Zero()).omega_B_radps2;
  const Eigen::Vector3d got = m.omega_dot(
      x.omega_B_radps, AirInput{air.airspeed_mps, air.alpha_rad, air.beta_rad}, u.deflection_rad);
  CHECK((got - expected).norm() < 1e-12 * (1.0 + expected.norm()));
  AND_THEN("factor 0.75 scales the torques, not the gyroscopic term") {
    const TurnRateModel m75 = turn_rate_model_at(0.75);
    const Eigen::Vector3d w = x.omega_B_radps;
    const AirInput a{air.airspeed_mps, air.alpha_rad, air.beta_rad};
    CHECK((m75.moment_B_Nm(w, a, u.deflection_rad) - 0.75 * m.moment_B_Nm(w, a, u.deflection_rad))
              .norm() < 1e-12);
  }
}

SCENARIO("Bad model parameters are refused") {
  TurnRateModel::Params p;
  p.aircraft = testing::smac_aircraft();
  p.torque_factor = 0.0;
  CHECK_THROWS_WITH(TurnRateModel(p), Catch::Contains("torque_factor"));
}
