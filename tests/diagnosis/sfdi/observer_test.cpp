// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include <Eigen/LU>

#include "diagnosis/sfdi/model_uncertainty.h"
#include "diagnosis/sfdi/sfdi_observer.h"
#include "tests/support/smac_aircraft.h"

using namespace fdisim;
using namespace fdisim::diagnosis::sfdi;

namespace {

SfdiObserver::Params smac_params(ObserverVariant v = ObserverVariant::kfi) {
  SfdiObserver::Params p;
  p.aircraft = testing::smac_aircraft();
  p.trim = plant::TrimRequest{30.0, 100.0, 0.0};
  p.variant = v;
  p.warmup_steps = 0;
  return p;
}

SfdiObserver::Input trim_input(const SfdiObserver& obs) {
  SfdiObserver::Input in;
  in.deflection_rad = obs.model().trim().deflection_rad;
  in.throttle = obs.model().trim().throttle;
  in.y_m = obs.model().output(obs.model().trim_state(), obs.model().trim_controls());
  return in;
}

}  // namespace

SCENARIO("The observer model's Jacobians are those of its own f and h", "[sfdi][observer]") {
  const SfdiObserver obs(smac_params());
  const ObserverModel& m = obs.model();
  const plant::LinearModel lm = m.linearize();
  REQUIRE(lm.A.rows() == kObserverStates);
  REQUIRE(lm.C.rows() == kOutputs);
  const plant::ControlState u0 = m.trim_controls();
  const Eigen::VectorXd x0 = m.trim_state();
  const Eigen::MatrixXd A = plant::central_difference_jacobian(
      [&](const Eigen::VectorXd& x) { return Eigen::VectorXd(m.derivative(x, u0)); }, x0, 1e-6);
  const Eigen::MatrixXd C = plant::central_difference_jacobian(
      [&](const Eigen::VectorXd& x) { return Eigen::VectorXd(m.output(x, u0)); }, x0, 1e-6);
  CHECK((A - lm.A).cwiseAbs().maxCoeff() < 1e-5 * (1.0 + lm.A.cwiseAbs().maxCoeff()));
  CHECK((C - lm.C).cwiseAbs().maxCoeff() < 1e-5 * (1.0 + lm.C.cwiseAbs().maxCoeff()));
  THEN("the trim point is an equilibrium of the model") {
    CHECK(m.derivative(m.trim_state(), u0).cwiseAbs().maxCoeff() < 1e-6);
  }
  THEN("A is invertible, as the DC-gain argument of the Appendix needs") {
    CHECK(lm.A.fullPivLu().isInvertible());
  }
}

SCENARIO("The gain is a stabilising steady-state Kalman gain", "[sfdi][observer]") {
  for (ObserverVariant v : {ObserverVariant::kfi, ObserverVariant::kf}) {
    const SfdiObserver obs(smac_params(v));
    const ObserverGain& g = obs.gain();
    const int na = v == ObserverVariant::kfi ? kObserverStates + kOutputs : kObserverStates;
    CHECK(g.K.rows() == na);
    CHECK(g.K.cols() == kOutputs);
    CHECK(g.dare.converged);
    CHECK(g.dare.residual < 1e-9 * (1.0 + g.P_prior.cwiseAbs().maxCoeff()));
    CHECK(g.closed_loop_radius < 1.0);
  }
}

SCENARIO("KFI's steady state on a constant bias equals the bias (SFDI Appendix, DC gain I)",
         "[sfdi][observer]") {
  const SfdiObserver obs(smac_params());
  const ObserverGain& g = obs.gain();
  GIVEN("the linear filter error dynamics x+ = (I - K C) Phi x+ + K d") {
    const int na = static_cast<int>(g.Phi.rows());
    const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(na, na);
    const Eigen::MatrixXd dc = (I - (I - g.K * g.C) * g.Phi).lu().solve(g.K);
    THEN("the integrators take the whole bias and the states none") {
      CHECK((dc.bottomRows(kOutputs) - Eigen::MatrixXd::Identity(kOutputs, kOutputs))
                .cwiseAbs()
                .maxCoeff() < 1e-8);
      CHECK(dc.topRows(kObserverStates).cwiseAbs().maxCoeff() < 1e-8);
    }
  }
  GIVEN("the nonlinear observer fed the trim outputs plus a bias on one channel") {
    // Small enough for the linear design to hold. Held with trim inputs, larger lateral
    // biases (r ~0.05 rad/s, ay ~0.4 m/s^2) read to the observer as a turn: its roll estimate
    // runs away and it reports `diverged` (see README.md).
    OutputVector bias;
    bias << 2.0, 0.03, 0.03, 0.05, 0.05, 0.02, 0.5, 0.2, 0.5;
    for (int ch = 0; ch < kOutputs; ++ch) {
      SfdiObserver o(smac_params());
      SfdiObserver::Input in = trim_input(o);
      in.y_m[ch] += bias[ch];
      // The slowest mode of the observer error (airspeed against the ax bias, the pitot
      // noise being 5 m/s) has a time constant of about 33 s: 500 s to settle.
      for (int k = 0; k < 5000; ++k) o.step(in);
      THEN("y_I converges to the bias on that channel, zero elsewhere: channel " << ch) {
        OutputVector expected = OutputVector::Zero();
        expected[ch] = bias[ch];
        const OutputVector err = o.integrators() - expected;
        for (int i = 0; i < kOutputs; ++i) {
          CHECK(std::abs(err[i]) < 1e-3 * bias[i]);
        }
        CHECK((o.state_estimate() - o.model().trim_state()).cwiseAbs().maxCoeff() < 1e-3);
      }
    }
  }
}

SCENARIO("The KF variant reports its output error instead", "[sfdi][observer]") {
  SfdiObserver o(smac_params(ObserverVariant::kf));
  SfdiObserver::Input in = trim_input(o);
  in.y_m[3] += 0.05;
  for (int k = 0; k < 500; ++k) o.step(in);
  THEN("no integrators, and the p error stays (the state cannot explain a constant p bias)") {
    CHECK(o.integrators().cwiseAbs().maxCoeff() == 0.0);
    CHECK(o.output().residual[3] < -0.01);  // y_hat - y_m
  }
}

SCENARIO("A lateral bias beyond the linear range is reported as divergence", "[sfdi][observer]") {
  SfdiObserver o(smac_params());
  SfdiObserver::Input in = trim_input(o);
  in.y_m[5] += 0.1;  // 5.7 deg/s on r, no input to explain it
  bool diverged = false;
  for (int k = 0; k < 2000 && !diverged; ++k) diverged = o.step(in).diverged;
  CHECK(diverged);
  CHECK_FALSE(o.output().valid);
  CHECK(o.state_estimate().allFinite());
  CHECK(std::abs(o.state_estimate()[6]) < 1.2);
}

SCENARIO("The observer's contract", "[sfdi][observer]") {
  SfdiObserver o(smac_params());
  const std::vector<std::string> names = o.signal_names();
  CHECK(names.size() == o.values().size());
  CHECK(names.front() == "y_hat.V");
  CHECK(names[kOutputs + 3] == "residual.p");
  CHECK(names.back() == "diverged");
  WHEN("a measurement is not finite") {
    SfdiObserver::Input in = trim_input(o);
    o.step(in);
    const ObserverState before = o.state_estimate();
    in.y_m[4] = std::numeric_limits<double>::quiet_NaN();
    const SfdiObserver::Output& out = o.step(in);
    THEN("the step is reported invalid and the state held") {
      CHECK_FALSE(out.valid);
      CHECK(o.state_estimate() == before);
    }
  }
  SfdiObserver::Params bad = smac_params();
  bad.dt_s = 0.0;
  CHECK_THROWS_WITH(SfdiObserver(bad), Catch::Contains("sfdi.dt_s"));
  bad = smac_params();
  bad.model_uncertainty = 1.5;
  CHECK_THROWS_AS(SfdiObserver(bad), std::invalid_argument);
  bad = smac_params();
  bad.gain = default_gain_design(0.1);
  bad.gain.measurement_std.resize(3);
  CHECK_THROWS_AS(SfdiObserver(bad), std::invalid_argument);
}

SCENARIO("Model uncertainty scales the derivatives of the diagnoser's copy only",
         "[sfdi][observer]") {
  const plant::AircraftParams a = testing::smac_aircraft();
  const plant::AircraftParams b = with_derivative_error(a, 0.1);
  CHECK(b.CZ.alpha == Approx(1.1 * a.CZ.alpha));
  CHECK(b.CZ.constant == a.CZ.constant);
  CHECK(b.surfaces[2].dCm == Approx(1.1 * a.surfaces[2].dCm));
  CHECK(b.mass_kg == a.mass_kg);
}
