// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <cmath>

#include "model/linearize.h"
#include "model/trim.h"
#include "smac_aircraft.h"

using namespace fdisim::plant;
using namespace fdisim::model;
using namespace fdisim::numerics;

namespace {

struct Trimmed {
  AircraftModel model{test::smac_aircraft()};
  TrimPoint trim = trim_straight_and_level(model, TrimRequest{30.0, 100.0, 0.0});
  ControlState controls() const {
    ControlState u;
    u.deflection_rad = trim.deflection_rad;
    u.throttle = trim.throttle;
    return u;
  }
};

int col(EulerState s) { return static_cast<int>(s); }
int row(OutputChannel c) { return static_cast<int>(c); }

}  // namespace

SCENARIO("The linearisation at trim matches the analytic derivatives", "[plant][linearize]") {
  const Trimmed t;
  const AircraftParams& P = t.model.params();
  const LinearModel lm = linearize(t.model, t.trim.state, t.controls());
  const int n_surfaces = static_cast<int>(P.surfaces.size());

  const Eigen::Vector3d v = t.trim.state.velocity_B_mps;
  const double V = v.norm();
  const double qbar_S = 0.5 * P.air_density_kgpm3 * V * V * P.wing_area_m2;
  const Eigen::Matrix3d I_inv = P.inertia_B_kgm2.inverse();
  const double theta = t.trim.alpha_rad;  // level flight: pitch = alpha

  REQUIRE(lm.A.rows() == 12);
  REQUIRE(lm.B.cols() == n_surfaces + 1);
  REQUIRE(lm.C.rows() == 9);
  CHECK(lm.state_names.at(7) == "theta");
  CHECK(lm.output_names.at(0) == "V");
  CHECK(lm.input_names.back() == "throttle");

  THEN("the operating point is the trim: its states, commands and outputs") {
    REQUIRE(validated(lm, "linearize").x_op.size() == 12);
    const EulerStateVector z0 = euler_state_of(t.trim.state);
    CHECK(lm.x_op == Eigen::VectorXd(z0));
    for (int i = 0; i < n_surfaces; ++i) CHECK(lm.u_op(i) == t.trim.deflection_rad[i]);
    CHECK(lm.u_op(n_surfaces) == t.trim.throttle);
    CHECK(lm.y_op(row(OutputChannel::airspeed)) == Approx(V));
    CHECK(lm.y_op(row(OutputChannel::alpha)) == Approx(t.trim.alpha_rad));
    CHECK(lm.y_op(row(OutputChannel::q)) == Approx(0.0).margin(1e-12));
  }

  THEN("the control columns are I^-1 qbar S (b dCl, c dCm, b dCn) and T_max / m") {
    for (int i = 0; i < n_surfaces; ++i) {
      const SurfaceParams& s = P.surfaces[static_cast<std::size_t>(i)];
      const Eigen::Vector3d expected =
          I_inv * (qbar_S * Eigen::Vector3d(P.span_m * s.dCl, P.chord_m * s.dCm, P.span_m * s.dCn));
      for (int k = 0; k < 3; ++k) {
        CHECK(lm.B(col(EulerState::p) + k, i) == Approx(expected[k]).margin(1e-6));
      }
    }
    CHECK(lm.B(col(EulerState::u), n_surfaces) == Approx(P.thrust.max_thrust_N / P.mass_kg));
    CHECK(lm.D(row(OutputChannel::ax), n_surfaces) == Approx(P.thrust.max_thrust_N / P.mass_kg));
  }
  THEN("roll damping is I^-1 qbar S b C_lp b / 2V (no gyroscopic term at omega = 0)") {
    const Eigen::Vector3d expected =
        I_inv * Eigen::Vector3d(qbar_S * P.span_m * P.Cl.p_hat * P.span_m / (2.0 * V), 0.0,
                                qbar_S * P.span_m * P.Cn.p_hat * P.span_m / (2.0 * V));
    for (int k = 0; k < 3; ++k) {
      CHECK(lm.A(col(EulerState::p) + k, col(EulerState::p)) == Approx(expected[k]).margin(1e-6));
    }
  }
  THEN("gravity and the Euler kinematics (SFDI Eq. 2a, 2c) appear as expected") {
    CHECK(lm.A(col(EulerState::u), col(EulerState::theta)) ==
          Approx(-P.gravity_mps2 * std::cos(theta)).epsilon(1e-6));
    CHECK(lm.A(col(EulerState::v), col(EulerState::phi)) ==
          Approx(P.gravity_mps2 * std::cos(theta)).epsilon(1e-6));
    CHECK(lm.A(col(EulerState::theta), col(EulerState::q)) == Approx(1.0).epsilon(1e-8));
    CHECK(lm.A(col(EulerState::phi), col(EulerState::r)) == Approx(std::tan(theta)).epsilon(1e-6));
    CHECK(lm.A(col(EulerState::psi), col(EulerState::r)) ==
          Approx(1.0 / std::cos(theta)).epsilon(1e-6));
    CHECK(lm.A(col(EulerState::down), col(EulerState::theta)) == Approx(-V).epsilon(1e-6));
  }
  THEN("the air-data rows are those of SFDI Eq. (1)") {
    const double uw2 = v.x() * v.x() + v.z() * v.z();
    CHECK(lm.C(row(OutputChannel::airspeed), col(EulerState::u)) == Approx(v.x() / V));
    CHECK(lm.C(row(OutputChannel::airspeed), col(EulerState::w)) == Approx(v.z() / V));
    CHECK(lm.C(row(OutputChannel::alpha), col(EulerState::w)) == Approx(v.x() / uw2));
    CHECK(lm.C(row(OutputChannel::alpha), col(EulerState::u)) == Approx(-v.z() / uw2));
    CHECK(lm.C(row(OutputChannel::beta), col(EulerState::v)) == Approx(1.0 / V));
    CHECK(lm.C(row(OutputChannel::q), col(EulerState::q)) == Approx(1.0));
    CHECK(lm.C(row(OutputChannel::q), col(EulerState::p)) == Approx(0.0).margin(1e-12));
  }
}

SCENARIO("The linear model predicts a small nonlinear excursion", "[plant][linearize]") {
  const Trimmed t;
  LinearizationOptions opt;
  opt.states = {EulerState::u, EulerState::v, EulerState::w,   EulerState::p,
                EulerState::q, EulerState::r, EulerState::phi, EulerState::theta};
  const LinearModel lm = linearize(t.model, t.trim.state, t.controls(), opt);
  REQUIRE(lm.A.rows() == 8);
  GIVEN("a perturbation of every kept state") {
    Eigen::VectorXd dx(8);
    dx << 0.01, -0.02, 0.015, 0.001, -0.002, 0.0015, 0.001, -0.001;
    const EulerStateVector z0 = euler_state_of(t.trim.state);
    EulerStateVector z = z0;
    for (int i = 0; i < 8; ++i) z[i] += dx[i];
    const EulerStateVector dz =
        euler_state_derivative(t.model, z, t.controls(), Eigen::Vector3d::Zero());
    THEN("A dx matches the nonlinear derivative to second order") {
      const Eigen::VectorXd lin = lm.A * dx;
      CHECK((dz.head<8>() - lin).cwiseAbs().maxCoeff() < 1e-3 * lin.cwiseAbs().maxCoeff() + 1e-6);
    }
  }
}

SCENARIO("Bad linearisation requests are refused", "[plant][linearize]") {
  const Trimmed t;
  ControlState bad = t.controls();
  bad.deflection_rad.resize(2);
  CHECK_THROWS_AS(linearize(t.model, t.trim.state, bad), std::invalid_argument);
  LinearizationOptions twice;
  twice.states = {EulerState::u, EulerState::u};
  CHECK_THROWS_AS(linearize(t.model, t.trim.state, t.controls(), twice), std::invalid_argument);
}

SCENARIO("Central differences are exact for a quadratic", "[plant][linearize]") {
  auto f = [](const Eigen::VectorXd& z) {
    Eigen::VectorXd y(2);
    y << z[0] * z[0] + 3.0 * z[1], z[0] * z[1];
    return y;
  };
  Eigen::VectorXd z0(2);
  z0 << 2.0, -1.0;
  const Eigen::MatrixXd J = central_difference_jacobian(f, z0);
  CHECK(J(0, 0) == Approx(4.0));
  CHECK(J(0, 1) == Approx(3.0));
  CHECK(J(1, 0) == Approx(-1.0));
  CHECK(J(1, 1) == Approx(2.0));
}
