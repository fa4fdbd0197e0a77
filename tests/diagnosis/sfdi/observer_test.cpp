// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include <Eigen/LU>

#include "diagnosis/sfdi/model_uncertainty.h"
#include "diagnosis/sfdi/sfdi_observer.h"
#include "diagnosis/sfdi/turbulence_noise.h"
#include "model/wind_model.h"
#include "tests/support/smac_aircraft.h"

using namespace fdisim;
using namespace fdisim::diagnosis::sfdi;

namespace {

SfdiObserver::Params smac_params(ObserverVariant v = ObserverVariant::kfi) {
  SfdiObserver::Params p;
  p.aircraft = testing::smac_aircraft();
  p.trim = model::TrimRequest{30.0, 100.0, 0.0};
  p.variant = v;
  p.warmup_steps = 0;
  return p;
}

SfdiObserver::Input trim_input(const SfdiObserver& obs) {
  SfdiObserver::Input in;
  in.deflection_rad = obs.model().trim().deflection_rad;
  in.throttle = obs.model().trim().throttle;
  in.y_m = obs.model().output(obs.model().trim_state(), obs.model().trim_controls());
  in.attitude_rad = obs.model().trim_state().tail<2>();  // roll, pitch (attitude aiding)
  return in;
}

}  // namespace

SCENARIO("The observer model's Jacobians are those of its own f and h", "[sfdi][observer]") {
  const SfdiObserver obs(smac_params());
  const ObserverModel& m = obs.model();
  const numerics::LinearModel lm = m.linearize();
  REQUIRE(lm.A.rows() == kObserverStates);
  REQUIRE(lm.C.rows() == kOutputs);
  const model::ControlState u0 = m.trim_controls();
  const Eigen::VectorXd x0 = m.trim_state();
  const Eigen::MatrixXd A = model::central_difference_jacobian(
      [&](const Eigen::VectorXd& x) { return Eigen::VectorXd(m.derivative(x, u0)); }, x0, 1e-6);
  const Eigen::MatrixXd C = model::central_difference_jacobian(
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
    CHECK(g.K.cols() == kOutputs + 2);  // Eq. (5) and the roll/pitch aiding rows
    CHECK(g.dare.converged);
    CHECK(g.dare.residual < 1e-9 * (1.0 + g.P_prior.cwiseAbs().maxCoeff()));
    CHECK(g.closed_loop_radius < 1.0);
  }
  SfdiObserver::Params unaided = smac_params();
  unaided.attitude_aiding = false;
  const SfdiObserver obs(unaided);
  CHECK(obs.gain().K.rows() == kObserverStates + kOutputs);
  CHECK(obs.gain().K.cols() == kOutputs);
  CHECK(obs.gain().closed_loop_radius < 1.0);
  SfdiObserver::Params heading = smac_params();
  heading.heading_aiding = true;  // psi a ninth state, the yaw a twelfth row
  const SfdiObserver h(heading);
  CHECK(h.gain().K.rows() == kObserverStates + 1 + kOutputs);
  CHECK(h.gain().K.cols() == kOutputs + 3);
  CHECK(h.gain().dare.converged);
  CHECK(h.gain().closed_loop_radius < 1.0);
  SfdiObserver::Params bad = smac_params();
  bad.attitude_aiding = false;
  bad.heading_aiding = true;
  CHECK_THROWS_WITH(SfdiObserver(bad), Catch::Contains("heading_aiding"));
}

SCENARIO("KFI's steady state on a constant bias equals the bias (SFDI Appendix, DC gain I)",
         "[sfdi][observer]") {
  const SfdiObserver obs(smac_params());
  const ObserverGain& g = obs.gain();
  GIVEN("the linear filter error dynamics x+ = (I - K C) Phi x+ + K d") {
    const int na = static_cast<int>(g.Phi.rows());
    const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(na, na);
    // Biases on the nine integrated outputs of Eq. (5) (the attitude aiding rows have none).
    const Eigen::MatrixXd dc = (I - (I - g.K * g.C) * g.Phi).lu().solve(g.K).leftCols(kOutputs);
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

SCENARIO("An r bias is absorbed by its integrator with attitude aiding", "[sfdi][observer]") {
  SfdiObserver o(smac_params());
  SfdiObserver::Input in = trim_input(o);
  in.y_m[5] += 0.1;  // 5.7 deg/s on r: diverges without aiding (next scenario)
  for (int k = 0; k < 2000; ++k) o.step(in);
  CHECK_FALSE(o.output().diverged);
  CHECK(o.integrators()[5] == Approx(0.1).epsilon(1e-3));
  CHECK(std::abs(o.state_estimate()[6]) < 1e-3);  // no roll error
}

SCENARIO("A lateral bias beyond the linear range is reported as divergence", "[sfdi][observer]") {
  SfdiObserver::Params unaided = smac_params();
  unaided.attitude_aiding = false;  // the paper's Eq. (5) outputs only
  SfdiObserver o(unaided);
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
  const model::AircraftParams a = testing::smac_aircraft();
  const model::AircraftParams b = with_derivative_error(a, 0.1);
  CHECK(b.CZ.alpha == Approx(1.1 * a.CZ.alpha));
  CHECK(b.CZ.constant == a.CZ.constant);
  CHECK(b.surfaces[2].dCm == Approx(1.1 * a.surfaces[2].dCm));
  CHECK(b.mass_kg == a.mass_kg);
}

SCENARIO("Turbulence as process noise: the plant's Dryden model at trim", "[sfdi][observer]") {
  const SfdiObserver obs(smac_params());
  const ObserverModel& m = obs.model();
  const TurbulenceNoise t = turbulence_noise(m, SfdiObserver::light_turbulence());
  THEN("the measured rms agree with MIL-F-8785C light turbulence at 100 m") {
    model::WindParams wp;
    wp.dryden = SfdiObserver::light_turbulence();
    wp.dryden.wingspan_m = m.aircraft().params().span_m;
    const model::DrydenIntensity in = model::WindModel(wp).intensity(100.0);
    for (int i = 0; i < 3; ++i) CHECK(t.rms[i] == Approx(in.sigma_mps[i]).epsilon(0.25));
    CHECK(t.rms[3] == Approx(in.sigma_p_radps).epsilon(0.25));
    CHECK((t.intensity.array() > 0.0).all());
  }
  THEN("omega_g enters as minus the aerodynamic rate damping (at trim the rates are zero)") {
    const numerics::LinearModel lm = m.linearize();
    const Eigen::Matrix3d damping = lm.A.block(3, 3, 3, 3);
    CHECK((t.E.block<3, 3>(3, 3) + damping).cwiseAbs().maxCoeff() <
          1e-5 * (1.0 + damping.cwiseAbs().maxCoeff()));
    CHECK(t.E.block<3, 3>(0, 0) == Eigen::Matrix3d::Identity());
    CHECK(t.E.bottomRows<2>().cwiseAbs().maxCoeff() == 0.0);
  }
  THEN("the design adds E W E' to the process noise") {
    REQUIRE(obs.gain_design().process_density_extra.rows() == kObserverStates);
    const Eigen::MatrixXd expected = t.E * t.intensity.asDiagonal() * t.E.transpose();
    CHECK((obs.gain_design().process_density_extra - expected).cwiseAbs().maxCoeff() < 1e-12);
  }
}
