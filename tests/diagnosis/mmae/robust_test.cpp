// SPDX-License-Identifier: MIT
// What the robust presets add to Rupp's banks (issue 22): held verdicts, the evidence margin
// and turbulence in the filters' model.
#include <cmath>

#include <catch2/catch.hpp>

#include "diagnosis/mmae/declaration.h"
#include "diagnosis/mmae/turbulence_noise.h"
#include "thesis_setup.h"

using namespace fdisim::diagnosis;
using namespace fdisim::diagnosis::testing;
using fdisim::numerics::LinearModel;

namespace {
constexpr double kPi = 3.14159265358979323846;

Eigen::VectorXd probabilities(double nf, double a, double b) {
  Eigen::VectorXd p(3);
  p << nf, a, b;
  return p;
}
}  // namespace

TEST_CASE(
    "Held verdict: kept through ambiguity, replaced by a declaration, released by no failure") {
  DeclarationParams dp;
  dp.dwell_steps = 3;
  dp.hold = true;
  dp.release_dwell_steps = 5;
  Declaration d(dp, 0);
  const Eigen::VectorXd healthy = probabilities(0.98, 0.01, 0.01);
  const Eigen::VectorXd first = probabilities(0.05, 0.9, 0.05);
  const Eigen::VectorXd second = probabilities(0.05, 0.05, 0.9);
  const Eigen::VectorXd ambiguous = probabilities(0.05, 0.5, 0.45);
  for (int k = 0; k < 10; ++k) d.step(healthy);  // the "no fault" verdict a healthy flight keeps
  CHECK(d.declared() == -1);
  CHECK_FALSE(d.fault_detected());
  for (int k = 0; k < 4; ++k) d.step(ambiguous);  // detected for 4 < 5 steps: still no fault
  CHECK_FALSE(d.fault_detected());
  d.step(ambiguous);
  CHECK(d.fault_detected());  // held as long as a release takes
  CHECK(d.declared() == -1);
  d.step(healthy);
  CHECK_FALSE(d.fault_detected());
  for (int k = 0; k < 3; ++k) d.step(first);
  CHECK(d.declared() == 1);
  for (int k = 0; k < 20; ++k) d.step(ambiguous);  // without hold: -1 here
  CHECK(d.declared() == 1);
  CHECK(d.fault_detected());
  d.step(second);
  d.step(second);
  CHECK(d.declared() == 1);  // the other one not yet held for the dwell
  d.step(second);
  CHECK(d.declared() == 2);
  for (int k = 0; k < 4; ++k) d.step(healthy);
  CHECK(d.declared() == 2);  // no failure confirmed for 4 < 5 steps
  CHECK(d.fault_detected());
  d.step(healthy);
  CHECK(d.declared() == -1);
  CHECK_FALSE(d.fault_detected());
  d.reset(1);
  CHECK(d.declared() == 1);
  dp.release_dwell_steps = 0;
  CHECK_THROWS_WITH(Declaration(dp, 0), Catch::Contains("release_dwell_steps"));
}

TEST_CASE("Evidence margin: every failure hypothesis loses margin * ts nats per step") {
  // Without the floor the log ratio to no failure is the sum of the log density differences,
  // so two banks fed the same data differ by exactly steps * margin * ts in it.
  const double margin = 2.0;
  const int steps = 40;
  Mmae::Params mp = thesis_mmae_params();
  mp.p_floor = 0.0;
  Emmae::Params ep = thesis_emmae_params();
  ep.p_floor = 0.0;
  Mmae mmae(mp), mmae_m([&] {
    Mmae::Params q = mp;
    q.evidence_margin_per_s = margin;
    return q;
  }());
  Emmae emmae(ep), emmae_m([&] {
    Emmae::Params q = ep;
    q.evidence_margin_per_s = margin;
    return q;
  }());
  const LinearModel m = rupp_a8_model();
  LinearTruth truth(m, 5);
  const auto command = sine_inputs(0.0873, 1.0, true);
  Eigen::VectorXd a, b, c, d;
  for (int k = 0; k < steps; ++k) {
    const Eigen::VectorXd y = truth.measure_deviation();
    const Eigen::VectorXd cmd = command(k * 0.005);
    const Eigen::VectorXd u = truth.actuate(cmd);
    a = mmae.step({m.u_op + cmd, m.y_op + y}).probabilities;
    b = mmae_m.step({m.u_op + cmd, m.y_op + y}).probabilities;
    c = emmae.step({m.u_op + cmd, m.y_op + y}).probabilities;
    d = emmae_m.step({m.u_op + cmd, m.y_op + y}).probabilities;
    truth.advance(u, 0.005);
  }
  const double expected = -steps * margin * 0.005;
  for (Eigen::Index k = 1; k < a.size(); ++k) {
    CHECK(std::log(b(k) / b(0)) - std::log(a(k) / a(0)) == Approx(expected).margin(1e-9));
  }
  for (Eigen::Index k = 1; k < c.size(); ++k) {
    CHECK(std::log(d(k) / d(0)) - std::log(c(k) / c(0)) == Approx(expected).margin(1e-9));
  }
  ep.evidence_margin_per_s = -1.0;
  CHECK_THROWS_WITH(Emmae(ep), Catch::Contains("evidence_margin_per_s"));
}

TEST_CASE("Turbulence noise: the derived intensities on a hand-made model") {
  LinearModel m;
  m.state_names = {"u_mps", "w_mps", "p_radps", "phi_rad"};
  m.A = Eigen::MatrixXd::Zero(4, 4);
  m.A(2, 2) = -50.0;  // roll damping L_p
  m.A(3, 2) = 1.0;    // phi' = p
  m.A(0, 1) = 0.3;
  m.B = Eigen::MatrixXd::Zero(4, 1);
  m.C = Eigen::MatrixXd::Zero(3, 4);
  m.C(0, 1) = 1.0;  // reads w
  m.C(1, 2) = 1.0;  // two gyros read p
  m.C(2, 2) = 1.0;
  m.D = Eigen::MatrixXd::Zero(3, 1);
  m.x_op = Eigen::VectorXd::Zero(4);
  m.u_op = Eigen::VectorXd::Zero(1);
  m.y_op = Eigen::VectorXd::Zero(3);
  Normalization n;
  n.x_scale = Eigen::Vector4d(5.0, 1.0, 0.1, 0.04);
  n.y_scale = Eigen::Vector3d(1.0, 0.1, 0.2);
  fdisim::model::DrydenIntensity d;
  d.sigma_mps = Eigen::Vector3d(1.0, 1.1, 0.8);
  d.scale_length_m = Eigen::Vector3d(200.0, 200.0, 50.0);
  d.sigma_p_radps = 0.2;
  const double V = 40.0, b = 2.0, ts = 0.005;
  const TurbulenceNoise t = turbulence_noise(m, n, d, V, b, ts);
  const double tau_p = 4.0 * b / (kPi * V);
  CHECK(t.process(0, 0) == Approx(2.0 * 1.0 / (200.0 / V) * ts / 25.0));
  CHECK(t.process(1, 1) == Approx(2.0 * 0.64 / (50.0 / V) * ts / 1.0));  // u, w only: no v
  CHECK(t.process(2, 2) == 0.0);                                         // p: in the outputs
  CHECK(t.process(3, 3) == Approx(2.0 * 0.04 * tau_p * ts / (0.04 * 0.04)));
  CHECK(t.process(0, 1) == 0.0);
  const double var = 0.04 * 50.0 * tau_p / (1.0 + 50.0 * tau_p);
  CHECK(t.measurement(1, 1) == Approx(var / 0.01));
  CHECK(t.measurement(1, 2) == Approx(var / 0.02));  // the same p_g in both gyros
  CHECK(t.measurement(0, 0) == 0.0);                 // air data read u, v, w themselves
  // The low-altitude intensity: sigma_w = 0.1 W20 at any altitude.
  CHECK(dryden_intensity(7.7, 100.0, 2.0).sigma_mps.z() == Approx(0.77));
}

TEST_CASE("Turbulence noise reaches every filter of both banks") {
  Emmae::Params ep = thesis_emmae_params();
  const int n = ep.model.states(), p = ep.model.outputs();
  ep.turbulence.process = 0.01 * Eigen::MatrixXd::Identity(n, n);
  ep.turbulence.measurement = 0.5 * Eigen::MatrixXd::Identity(p, p);
  const Emmae with(ep), without(thesis_emmae_params());
  const auto& kf = with.no_failure_filter().params();
  CHECK(kf.Gv.cols() == without.no_failure_filter().params().Gv.cols() + n);
  CHECK(kf.Rr.isApprox(without.no_failure_filter().params().Rr + ep.turbulence.measurement));
  CHECK(with.ekf(1).params().Qx == ep.turbulence.process);
  CHECK(with.ekf(1).params().Rr.isApprox(without.ekf(1).params().Rr + ep.turbulence.measurement));
  // One prediction from the same start: the EKF's Sigma grows by Qx in its state block.
  Emmae a(ep), b(thesis_emmae_params());
  const LinearModel m = rupp_a8_model();
  a.step({m.u_op, m.y_op});
  b.step({m.u_op, m.y_op});
  const Eigen::MatrixXd diff = a.ekf(1).Sigma_predicted() - b.ekf(1).Sigma_predicted();
  CHECK(diff.rows() == n + 1);
  CHECK(diff.trace() > 0.0);
  ep.turbulence.process = Eigen::MatrixXd::Identity(n + 1, n + 1);
  CHECK_THROWS_WITH(Emmae(ep), Catch::Contains("x"));
}
