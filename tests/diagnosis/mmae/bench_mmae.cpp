// SPDX-License-Identifier: MIT
// bench_mmae [steps]: wall-clock cost per step of the MMAE, hierarchical MMAE (level 0 and
// level 1) and EMMAE banks on the Rupp A.8 model with the thesis's hypotheses (ailerons 1-2,
// rudders 1-2, roll-rate and yaw-rate sensors 1-2). Inputs are the thesis's sine excitation,
// measurements a noise-free simulation of the Euler model, so the numbers do not depend on
// the data.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>

#include "diagnosis/mmae/emmae.h"
#include "diagnosis/mmae/mmae.h"
#include "diagnosis/mmae/rupp_model.h"
#include "diagnosis/mmae/turbulence_noise.h"
#include "numerics/discretize.h"

namespace {

using fdisim::numerics::DiscreteModel;
using fdisim::numerics::LinearModel;
namespace rupp = fdisim::diagnosis::rupp;

struct Signals {
  std::vector<Eigen::VectorXd> u, y;
};

Signals make_signals(const LinearModel& m, int steps, double ts) {
  const DiscreteModel d = fdisim::numerics::euler_discretize(m, ts);
  Signals s;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(m.states());
  for (int k = 0; k < steps; ++k) {
    const double t = k * ts;
    Eigen::VectorXd du = Eigen::VectorXd::Zero(m.inputs());
    du(rupp::kAileron1) = du(rupp::kAileron2) = 0.2618 * std::sin(t);
    du(rupp::kRudder1) = du(rupp::kRudder2) = -0.2618 * std::sin(t);
    s.y.push_back(m.y_op + m.C * x);
    s.u.push_back(m.u_op + du);
    x = d.Phi * x + d.Gamma * du;
  }
  return s;
}

double ns_per_step(const std::function<void(int)>& step, int steps) {
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < steps; ++k) step(k);
  const auto t1 = std::chrono::steady_clock::now();
  return std::chrono::duration<double, std::nano>(t1 - t0).count() / steps;
}

}  // namespace

int main(int argc, char** argv) {
  const int steps = argc > 1 ? std::atoi(argv[1]) : 4000;
  if (steps <= 0) {
    std::fprintf(stderr, "usage: bench_mmae [steps > 0]\n");
    return 2;
  }
  const LinearModel model = fdisim::diagnosis::rupp_a8_model();
  const Signals sig = make_signals(model, steps, 0.005);

  fdisim::diagnosis::Mmae::Params mp;
  mp.model = model;
  mp.normalization = fdisim::diagnosis::rupp_a9_normalization();
  mp.monitored_actuators = {rupp::kAileron1, rupp::kAileron2, rupp::kRudder1, rupp::kRudder2};
  mp.monitored_sensors = {rupp::kRollRate1, rupp::kRollRate2, rupp::kYawRate1, rupp::kYawRate2};

  fdisim::diagnosis::Mmae mmae(mp);
  const double mmae_ns = ns_per_step([&](int k) { mmae.step({sig.u[k], sig.y[k]}); }, steps);

  mp.dual_failures = true;
  fdisim::diagnosis::Mmae dual(mp);
  const double dual0_ns = ns_per_step([&](int k) { dual.step({sig.u[k], sig.y[k]}); }, steps);
  // Level 1: the measurements of roll-rate sensor 1 replaced by zeros until it is declared.
  fdisim::diagnosis::Mmae dual1(mp);
  for (int k = 0; k < steps && dual1.level() == 0; ++k) {
    Eigen::VectorXd y = sig.y[k];
    y(rupp::kRollRate1) = 0.0;
    dual1.step({sig.u[k], y});
  }
  double dual1_ns = std::nan("");
  if (dual1.level() == 1) {
    dual1_ns = ns_per_step(
        [&](int k) {
          Eigen::VectorXd y = sig.y[k];
          y(rupp::kRollRate1) = 0.0;
          dual1.step({sig.u[k], y});
        },
        steps);
  }

  fdisim::diagnosis::Emmae::Params ep;
  ep.model = model;
  ep.normalization = mp.normalization;
  for (int i : mp.monitored_actuators) ep.actuators.push_back({i, 0.001});
  for (int i : mp.monitored_sensors) ep.sensors.push_back({i, 0.001});
  fdisim::diagnosis::Emmae emmae(ep);
  const double emmae_ns = ns_per_step([&](int k) { emmae.step({sig.u[k], sig.y[k]}); }, steps);
  // The same bank with the jump rule (failure_ekf.h) as in emmae-thesis-matched-adaptive-*.
  ep.jump_window_steps = 5;
  for (auto& a : ep.actuators) a.Qp = 1e-6;
  for (auto& m : ep.sensors) m.Qp = 1e-6;
  fdisim::diagnosis::Emmae emmae_jump(ep);
  const double jump_ns = ns_per_step([&](int k) { emmae_jump.step({sig.u[k], sig.y[k]}); }, steps);

  // The robust presets (issue 22): evidence margin, held verdicts, light Dryden turbulence in
  // the filters' model at 100 m and 38.4 m/s (Rupp's aircraft, span 0.9 m); EMMAE with the
  // jump rule and R_r of the rate sensors' noise (0.02 rad/s over T_y = 0.1 rad/s).
  const fdisim::diagnosis::TurbulenceNoise turbulence = fdisim::diagnosis::turbulence_noise(
      model, mp.normalization, fdisim::diagnosis::dryden_intensity(7.7, 100.0, 0.9), 38.4, 0.9,
      0.005);
  mp.dual_failures = false;
  mp.evidence_margin_per_s = 1.0;
  mp.declaration.hold = true;
  mp.turbulence = turbulence;
  fdisim::diagnosis::Mmae mmae_robust(mp);
  const double mmae_robust_ns = ns_per_step(
      [&](int k) {
        mmae_robust.step({sig.u[k], sig.y[k]});
      },
      steps);
  ep.evidence_margin_per_s = 1.0;
  ep.declaration.hold = true;
  ep.turbulence = turbulence;
  ep.rr_diag = Eigen::VectorXd::Constant(model.outputs(), 0.04);
  fdisim::diagnosis::Emmae emmae_robust(ep);
  const double emmae_robust_ns = ns_per_step(
      [&](int k) {
        emmae_robust.step({sig.u[k], sig.y[k]});
      },
      steps);

  std::printf("bank                       filters  states  us/step  (steps %d, t_s 5 ms)\n", steps);
  std::printf("mmae                       %7d  %6d  %7.2f\n", mmae.filters_on_line(),
              model.states(), mmae_ns / 1000.0);
  std::printf("mmae hierarchical level 0  %7d  %6d  %7.2f\n", 9, model.states(), dual0_ns / 1000.0);
  std::printf("mmae hierarchical level 1  %7d  %6d  %7.2f\n", dual1.filters_on_line(),
              model.states(), dual1_ns / 1000.0);
  std::printf("emmae                      %7d  %6d  %7.2f  (8 EKFs with %d states)\n", 9,
              model.states(), emmae_ns / 1000.0, model.states() + 1);
  std::printf("emmae, jump rule           %7d  %6d  %7.2f  (window 5 steps)\n", 9, model.states(),
              jump_ns / 1000.0);
  std::printf("mmae, preset robust         %7d  %6d  %7.2f\n", mmae_robust.filters_on_line(),
              model.states(), mmae_robust_ns / 1000.0);
  std::printf("emmae, preset robust        %7d  %6d  %7.2f\n", 9, model.states(),
              emmae_robust_ns / 1000.0);
  std::printf("real-time budget at t_s = 5 ms: 5000 us/step\n");
  return 0;
}
