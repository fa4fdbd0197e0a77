// SPDX-License-Identifier: MIT
// Test harness: the linear model itself as the truth (x' = A x + B_fault u, RK4 with the
// input held over each t_s), with the noise of Rupp Sec. 3.5 from numerics::RandomStream, and a
// runner that steps a bank over one thesis experiment and measures its delays.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "diagnosis/mmae/emmae.h"
#include "diagnosis/mmae/mmae.h"
#include "diagnosis/mmae/rupp_model.h"
#include "numerics/linear_model.h"
#include "numerics/random.h"

namespace fdisim::diagnosis::testing {

using numerics::LinearModel;

/// One experiment: commanded deviations from trim, what the fault does to the actual inputs or
/// to the measurements from fault_time_s on, and which hypothesis is the truth.
struct Experiment {
  std::string name;
  double duration_s = 15.0;
  double fault_time_s = 4.5;
  std::function<Eigen::VectorXd(double t)> command;  ///< deviation, model input order
  /// Modifies the actual (noisy) input deviation at t >= fault_time_s; `at_fault` is the
  /// commanded deviation at the fault time (for lock-in-place).
  std::function<void(double t, const Eigen::VectorXd& at_fault, Eigen::VectorXd& u)> actuator_fault;
  /// Modifies the measured output deviation at t >= fault_time_s.
  std::function<void(double t, Eigen::VectorXd& y)> sensor_fault;
  int true_hypothesis = -1;  ///< index into the bank's hypothesis_names()
  std::uint64_t seed = 1;
};

/// Noise of Rupp Sec. 3.5: rate sensors variance 0.0004 (rad/s)^2, ailerons and rudders input
/// noise variance 0.0001 rad^2. The thesis gives none for u, v, w; we use 0.01 (m/s)^2.
struct TruthNoise {
  double rate_variance = 0.0004;
  double velocity_variance = 0.01;
  double surface_variance = 0.0001;
};

class LinearTruth {
 public:
  LinearTruth(LinearModel model, std::uint64_t seed, TruthNoise noise = {}, int substeps = 5)
      : m_(numerics::validated(model, "LinearTruth")),
        rng_(seed),
        noise_(noise),
        substeps_(substeps) {
    x_ = Eigen::VectorXd::Zero(m_.states());
  }

  /// Measurement at the current time (physical absolute), fault applied by the caller.
  Eigen::VectorXd measure_deviation() {
    Eigen::VectorXd y = m_.C * x_;
    for (int i = 0; i < m_.outputs(); ++i) {
      const bool rate = i <= rupp::kYawRate2;
      y(i) += std::sqrt(rate ? noise_.rate_variance : noise_.velocity_variance) * rng_.normal();
    }
    return y;
  }

  /// Actual input deviation: the command plus surface noise (ailerons and rudders).
  Eigen::VectorXd actuate(const Eigen::VectorXd& command) {
    Eigen::VectorXd u = command;
    for (int i : {rupp::kAileron1, rupp::kAileron2, rupp::kRudder1, rupp::kRudder2}) {
      u(i) += std::sqrt(noise_.surface_variance) * rng_.normal();
    }
    return u;
  }

  /// Advance t_s with the actual input deviation held (RK4, `substeps` substeps).
  void advance(const Eigen::VectorXd& u, double ts) {
    const double h = ts / substeps_;
    const Eigen::VectorXd Bu = m_.B * u;
    for (int s = 0; s < substeps_; ++s) {
      const Eigen::VectorXd k1 = m_.A * x_ + Bu;
      const Eigen::VectorXd k2 = m_.A * (x_ + 0.5 * h * k1) + Bu;
      const Eigen::VectorXd k3 = m_.A * (x_ + 0.5 * h * k2) + Bu;
      const Eigen::VectorXd k4 = m_.A * (x_ + h * k3) + Bu;
      x_ += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
  }

  const Eigen::VectorXd& x() const { return x_; }
  const LinearModel& model() const { return m_; }

 private:
  LinearModel m_;
  numerics::RandomStream rng_;
  TruthNoise noise_;
  int substeps_;
  Eigen::VectorXd x_;
};

/// What a run measured. Delays are from the fault time; -1 when it never happened.
struct RunMetrics {
  double detection_delay_s = -1.0;   ///< first fault_detected at or after the fault
  double isolation_delay_s = -1.0;   ///< first step from which the true hypothesis stays declared
  double first_isolation_s = -1.0;   ///< first step at which the true hypothesis is declared
  double longest_ambiguity_s = 0.0;  ///< longest run after detection with the truth not declared
  double wrong_declared_s = 0.0;     ///< total time a wrong failure hypothesis was declared
  int false_alarms = 0;              ///< rising edges of fault_detected before the fault
  int first_wrong = -1;              ///< first wrongly declared hypothesis after the fault
  double final_parameter = std::nan("");  ///< EMMAE: true hypothesis's parameter at the end
  double final_true_probability = 0.0;
  std::vector<double> t, p_true, p_nf, parameter, true_parameter;
};

inline void record_parameter(const Mmae::Output&, int, RunMetrics&) {}
inline void record_parameter(const Emmae::Output& out, int k, RunMetrics& r) {
  r.final_parameter = out.parameter(k);
  r.parameter.push_back(out.parameter(k));
}

inline void print_metrics(const std::string& name, const RunMetrics& r) {
  std::printf(
      "%-44s detect %6.3f s  isolate %6.3f s (first %6.3f)  ambiguity %5.2f s  "
      "wrong %5.2f s  false alarms %d  p_true(end) %.3f",
      name.c_str(), r.detection_delay_s, r.isolation_delay_s, r.first_isolation_s,
      r.longest_ambiguity_s, r.wrong_declared_s, r.false_alarms, r.final_true_probability);
  if (!std::isnan(r.final_parameter)) std::printf("  param(end) %.4f", r.final_parameter);
  std::printf("\n");
}

/// Runs `bank` (Mmae or Emmae) over the experiment with the truth `model`.
template <class Bank>
RunMetrics run_experiment(Bank& bank, const LinearModel& model, const Experiment& ex,
                          double ts = 0.005, TruthNoise noise = {}) {
  LinearTruth truth(model, ex.seed, noise);
  const int steps = static_cast<int>(std::lround(ex.duration_s / ts));
  const int fault_step = static_cast<int>(std::lround(ex.fault_time_s / ts));
  const Eigen::VectorXd at_fault = ex.command(fault_step * ts);
  RunMetrics r;
  bool detected_before = false;
  int first_detect = -1, stay_isolated = -1, ambiguity_run = 0, longest_run = 0;
  for (int k = 0; k < steps; ++k) {
    const double t = k * ts;
    const bool faulty = k >= fault_step;
    Eigen::VectorXd y = truth.measure_deviation();
    if (faulty && ex.sensor_fault) ex.sensor_fault(t, y);
    const Eigen::VectorXd cmd = ex.command(t);
    Eigen::VectorXd u = truth.actuate(cmd);
    if (faulty && ex.actuator_fault) ex.actuator_fault(t, at_fault, u);
    const auto out = bank.step({model.u_op + cmd, model.y_op + y});
    truth.advance(u, ts);

    if (!faulty) {
      if (out.fault_detected && !detected_before) ++r.false_alarms;
      detected_before = out.fault_detected;
      continue;
    }
    const double since = (k - fault_step) * ts;
    if (out.fault_detected && first_detect < 0) first_detect = k;
    const bool isolated = out.declared == ex.true_hypothesis;
    if (isolated && r.first_isolation_s < 0) r.first_isolation_s = since;
    if (isolated && stay_isolated < 0) stay_isolated = k;
    if (!isolated) stay_isolated = -1;
    if (out.declared >= 0 && !isolated) {
      r.wrong_declared_s += ts;
      if (r.first_wrong < 0) r.first_wrong = out.declared;
    }
    if (first_detect >= 0 && !isolated) {
      longest_run = std::max(longest_run, ++ambiguity_run);
    } else {
      ambiguity_run = 0;
    }
    r.t.push_back(t);
    r.p_true.push_back(out.probabilities(ex.true_hypothesis));
    r.p_nf.push_back(out.probabilities(0));
    r.final_true_probability = out.probabilities(ex.true_hypothesis);
    record_parameter(out, ex.true_hypothesis, r);
  }
  if (first_detect >= 0) r.detection_delay_s = (first_detect - fault_step) * ts;
  if (stay_isolated >= 0) r.isolation_delay_s = (stay_isolated - fault_step) * ts;
  r.longest_ambiguity_s = longest_run * ts;
  return r;
}

}  // namespace fdisim::diagnosis::testing
