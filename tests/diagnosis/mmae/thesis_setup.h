// SPDX-License-Identifier: MIT
// The banks and inputs of the thesis experiments (Rupp Sec. 3.5, 4.3) on the A.8 model.
#pragma once

#include <cmath>
#include <memory>

#include "diagnosis/mmae/emmae.h"
#include "diagnosis/mmae/mmae.h"
#include "diagnosis/mmae/rupp_model.h"
#include "linear_truth.h"

namespace fdisim::diagnosis::testing {

// Hypothesis indices of both banks: no failure, ailerons 1-2, rudders 1-2, p sensors 1-2,
// r sensors 1-2 (Rupp Eq. 3.39).
inline constexpr int kNoFailure = 0, kHypAileron1 = 1, kHypAileron2 = 2, kHypRudder1 = 3,
                     kHypRudder2 = 4, kHypRollRate1 = 5, kHypRollRate2 = 6;

inline Mmae::Params thesis_mmae_params() {
  Mmae::Params p;
  p.model = rupp_a8_model();
  p.normalization = rupp_a9_normalization();
  p.monitored_actuators = {rupp::kAileron1, rupp::kAileron2, rupp::kRudder1, rupp::kRudder2};
  p.monitored_sensors = {rupp::kRollRate1, rupp::kRollRate2, rupp::kYawRate1, rupp::kYawRate2};
  return p;  // t_s, Sigma0, Rv, Rr, floor, initial values: the defaults are Eq. 3.38-3.39
}

inline Emmae::Params thesis_emmae_params(double Qp_actuators = 0.001, double Qp_p1 = 0.001) {
  Emmae::Params p;
  p.model = rupp_a8_model();
  p.normalization = rupp_a9_normalization();
  for (int i : {rupp::kAileron1, rupp::kAileron2, rupp::kRudder1, rupp::kRudder2}) {
    p.actuators.push_back({i, Qp_actuators});
  }
  p.sensors.push_back({rupp::kRollRate1, Qp_p1});
  for (int i : {rupp::kRollRate2, rupp::kYawRate1, rupp::kYawRate2})
    p.sensors.push_back({i, 0.001});
  return p;  // Sigma10, Sigma30, Rv, Rr: the defaults are Eq. 4.61
}

/// u1 = u2 = a sin(w t), rudder 1 (and rudder 2 if both_rudders) = a sin(w t + pi): the inputs
/// of the figure captions of Sec. 3.5 and 4.3.
inline std::function<Eigen::VectorXd(double)> sine_inputs(double a, double w, bool both_rudders) {
  return [a, w, both_rudders](double t) {
    Eigen::VectorXd u = Eigen::VectorXd::Zero(6);
    u(rupp::kAileron1) = u(rupp::kAileron2) = a * std::sin(w * t);
    u(rupp::kRudder1) = a * std::sin(w * t + M_PI);
    if (both_rudders) u(rupp::kRudder2) = u(rupp::kRudder1);
    return u;
  };
}

inline auto hard_actuator(int i) {
  return [i](double, const Eigen::VectorXd&, Eigen::VectorXd& u) { u(i) = 0.0; };
}
inline auto locked_actuator(int i) {
  return [i](double, const Eigen::VectorXd& at_fault, Eigen::VectorXd& u) { u(i) = at_fault(i); };
}
inline auto jumped_actuator(int i, double position) {
  return [i, position](double, const Eigen::VectorXd&, Eigen::VectorXd& u) { u(i) = position; };
}
/// Square wave of amplitude a and period T starting high at t0.
inline auto square_actuator(int i, double a, double period, double t0) {
  return [=](double t, const Eigen::VectorXd&, Eigen::VectorXd& u) {
    const double phase = std::fmod(t - t0, period);
    u(i) = phase < 0.5 * period ? a : -a;
  };
}
/// Hard sensor failure: the sensor delivers its zero-mean white noise only (Rupp Sec. 3.4).
inline auto hard_sensor(int i, std::uint64_t seed) {
  auto rng = std::make_shared<numerics::RandomStream>(seed);
  return [i, rng](double, Eigen::VectorXd& y) { y(i) = 0.02 * rng->normal(); };
}

}  // namespace fdisim::diagnosis::testing
