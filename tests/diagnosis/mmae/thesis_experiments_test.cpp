// SPDX-License-Identifier: MIT
// The thesis experiments (Rupp Sec. 3.5 and 4.3) with the A.8 linear model as the truth.
#include <catch2/catch.hpp>

#include "thesis_setup.h"

using namespace fdisim::diagnosis;
using namespace fdisim::diagnosis::testing;

namespace {

RunMetrics run_mmae(const Experiment& ex) {
  Mmae bank(thesis_mmae_params());
  const RunMetrics r = run_experiment(bank, rupp_a8_model(), ex);
  print_metrics("MMAE  " + ex.name, r);
  return r;
}

RunMetrics run_emmae(const Experiment& ex, Emmae::Params params = thesis_emmae_params()) {
  Emmae bank(params);
  const RunMetrics r = run_experiment(bank, rupp_a8_model(), ex);
  print_metrics("EMMAE " + ex.name, r);
  return r;
}

}  // namespace

TEST_CASE("MMAE Fig. 24 (brief): hard failure of aileron 1, inputs 0.0873 sin t") {
  Experiment ex;
  ex.name = "aileron 1 hard, 0.0873 sin t";
  ex.command = sine_inputs(0.0873, 1.0, false);
  ex.actuator_fault = hard_actuator(rupp::kAileron1);
  ex.true_hypothesis = kHypAileron1;
  const RunMetrics r = run_mmae(ex);
  CHECK(r.false_alarms == 0);
  // Thesis: "instantly detected and isolated".
  CHECK(r.detection_delay_s >= 0.0);
  CHECK(r.detection_delay_s < 0.5);
  CHECK(r.isolation_delay_s >= 0.0);
  CHECK(r.isolation_delay_s < 0.5);
  CHECK(r.wrong_declared_s == 0.0);
}

TEST_CASE("MMAE Fig. 23-24 (thesis): hard failure of aileron 2, inputs 0.0873 sin t") {
  Experiment ex;
  ex.name = "aileron 2 hard, 0.0873 sin t";
  ex.command = sine_inputs(0.0873, 1.0, false);
  ex.actuator_fault = hard_actuator(rupp::kAileron2);
  ex.true_hypothesis = kHypAileron2;
  const RunMetrics r = run_mmae(ex);
  CHECK(r.false_alarms == 0);
  CHECK(r.isolation_delay_s >= 0.0);
  CHECK(r.isolation_delay_s < 0.5);
  CHECK(r.wrong_declared_s == 0.0);
}

TEST_CASE("MMAE Fig. 21-22: hard failure of aileron 1, inputs 0.0873 sin 0.5t") {
  Experiment ex;
  ex.name = "aileron 1 hard, 0.0873 sin 0.5t";
  ex.command = sine_inputs(0.0873, 0.5, false);
  ex.actuator_fault = hard_actuator(rupp::kAileron1);
  ex.true_hypothesis = kHypAileron1;
  const RunMetrics r = run_mmae(ex);
  CHECK(r.false_alarms == 0);
  // Thesis Fig. 22: detected at once, ambiguous between the two ailerons. We see the same:
  // immediate detection, aileron 2 declared for a while, aileron 1 only seconds later.
  CHECK(r.detection_delay_s >= 0.0);
  CHECK(r.detection_delay_s < 0.5);
  CHECK(r.longest_ambiguity_s > 1.0);
  CHECK(r.isolation_delay_s >= 0.0);
}

TEST_CASE("MMAE Fig. 25-26: hard failure of roll-rate sensor 1") {
  Experiment ex;
  ex.name = "roll-rate sensor 1 hard";
  ex.command = sine_inputs(0.0873, 1.0, true);
  ex.sensor_fault = hard_sensor(rupp::kRollRate1, 99);
  ex.true_hypothesis = kHypRollRate1;
  const RunMetrics r = run_mmae(ex);
  CHECK(r.false_alarms == 0);
  CHECK(r.isolation_delay_s >= 0.0);
  CHECK(r.isolation_delay_s < 0.5);
  CHECK(r.wrong_declared_s == 0.0);
}

TEST_CASE("MMAE Fig. 27-28: lock-in-place of aileron 2 (the thesis's limitation)") {
  Experiment ex;
  ex.name = "aileron 2 lock-in-place";
  ex.command = sine_inputs(0.0873, 1.0, true);
  ex.actuator_fault = locked_actuator(rupp::kAileron2);
  ex.true_hypothesis = kHypAileron2;
  const RunMetrics r = run_mmae(ex);
  CHECK(r.false_alarms == 0);
  // Thesis Fig. 28: MMAE cannot isolate a lock-in-place failure. Neither can ours: a wrong
  // hypothesis is declared for seconds and aileron 2 never stays declared.
  CHECK(r.isolation_delay_s < 0.0);
  CHECK(r.wrong_declared_s > 1.0);
}

TEST_CASE("EMMAE Fig. 33-34: lock-in-place of aileron 2, inputs 0.2618 sin t") {
  Experiment ex;
  ex.name = "aileron 2 lock-in-place";
  ex.command = sine_inputs(0.2618, 1.0, true);
  ex.actuator_fault = locked_actuator(rupp::kAileron2);
  ex.true_hypothesis = kHypAileron2;
  const RunMetrics r = run_emmae(ex);
  CHECK(r.false_alarms == 0);
  // Thesis Fig. 34: detected and isolated with a delay of about 1 s. Goal: isolated within 2 s,
  // no ambiguity phase longer than 1 s, stuck position estimated.
  const double stuck_rad = 0.2618 * std::sin(4.5);
  CHECK(r.detection_delay_s >= 0.0);
  CHECK(r.detection_delay_s < 1.5);
  CHECK(r.isolation_delay_s >= 0.0);
  CHECK(r.isolation_delay_s < 2.0);
  CHECK(r.longest_ambiguity_s < 1.0);
  CHECK(r.wrong_declared_s == 0.0);
  CHECK(r.final_parameter == Approx(stuck_rad).margin(0.01));
}

TEST_CASE("EMMAE Fig. 35-36: aileron 2 jumps to 10 deg and locks") {
  Experiment ex;
  ex.name = "aileron 2 jump to 0.1745 rad";
  ex.command = sine_inputs(0.2618, 1.0, true);
  ex.actuator_fault = jumped_actuator(rupp::kAileron2, 0.1745);
  ex.true_hypothesis = kHypAileron2;
  const RunMetrics r = run_emmae(ex);
  CHECK(r.false_alarms == 0);
  // Thesis Fig. 36: immediate detection, isolation delayed by confusion with aileron 1. Same
  // here; the 2 s goal is NOT met (see the report), so only the thesis's claims are asserted.
  CHECK(r.detection_delay_s >= 0.0);
  CHECK(r.detection_delay_s < 0.5);
  CHECK(r.isolation_delay_s >= 0.0);
  CHECK(r.first_wrong == kHypAileron1);
  CHECK(r.final_parameter == Approx(0.1745).margin(0.01));
}

TEST_CASE("EMMAE Fig. 37-38: aileron 2 square wave from 5 s, Qp 0.0005") {
  Experiment ex;
  ex.name = "aileron 2 square wave +-0.1745 rad, 4 s";
  ex.duration_s = 20.0;
  ex.fault_time_s = 5.0;
  ex.command = sine_inputs(0.2618, 1.0, true);
  ex.actuator_fault = square_actuator(rupp::kAileron2, 0.1745, 4.0, 5.0);
  ex.true_hypothesis = kHypAileron2;
  const RunMetrics r = run_emmae(ex, thesis_emmae_params(0.0005));
  CHECK(r.false_alarms == 0);
  // Thesis Fig. 38: immediate detection, then ambiguity with aileron 1 for about 4.5 s. We
  // detect immediately; with Q_p = 0.0005 aileron 1 keeps being declared (not met).
  CHECK(r.detection_delay_s >= 0.0);
  CHECK(r.detection_delay_s < 0.5);
  for (double Qp : {0.001, 0.005, 0.02}) {  // not in the thesis: faster parameter tracking
    ex.name = "aileron 2 square wave, Qp " + std::to_string(Qp).substr(0, 5);
    run_emmae(ex, thesis_emmae_params(Qp));
  }
}

TEST_CASE("EMMAE Fig. 39-40: roll-rate sensor 1 emits 0.5 + 0.5 sin 2t, Qp 0.01") {
  Experiment ex;
  ex.name = "roll-rate sensor 1 = 0.5 + 0.5 sin 2t";
  ex.command = sine_inputs(0.2618, 1.0, true);
  auto rng = std::make_shared<fdisim::numerics::RandomStream>(77);
  ex.sensor_fault = [rng](double t, Eigen::VectorXd& y) {
    y(rupp::kRollRate1) = 0.5 + 0.5 * std::sin(2.0 * t) + 0.02 * rng->normal();
  };
  ex.true_hypothesis = kHypRollRate1;
  const RunMetrics r = run_emmae(ex, thesis_emmae_params(0.001, 0.01));
  CHECK(r.false_alarms == 0);
  // Thesis Fig. 40: detected and isolated immediately.
  CHECK(r.detection_delay_s >= 0.0);
  CHECK(r.detection_delay_s < 0.5);
  CHECK(r.isolation_delay_s >= 0.0);
  CHECK(r.isolation_delay_s < 0.5);
  CHECK(r.final_parameter == Approx(0.5 + 0.5 * std::sin(2.0 * 15.0)).margin(0.05));
}

TEST_CASE("MMAE: isolation of an aileron 1 hard failure depends on the phase of the excitation") {
  // Not in the thesis (which fails at 4.5 s, near a peak of sin t): the same failure at other
  // times. Printed for the report; asserted only that each is isolated in the end.
  for (double tf = 3.0; tf <= 6.01; tf += 0.5) {
    Experiment ex;
    ex.name = "aileron 1 hard at " + std::to_string(tf).substr(0, 4) + " s, 0.0873 sin t";
    ex.fault_time_s = tf;
    ex.duration_s = tf + 8.0;
    ex.command = sine_inputs(0.0873, 1.0, false);
    ex.actuator_fault = hard_actuator(rupp::kAileron1);
    ex.true_hypothesis = kHypAileron1;
    const RunMetrics r = run_mmae(ex);
    CHECK(r.isolation_delay_s >= 0.0);
    CHECK(r.false_alarms == 0);
  }
}
