// SPDX-License-Identifier: MIT
#include "diagnosis/sfdi/sfdi_diagnoser.h"

#include <stdexcept>
#include <utility>

namespace fdisim::diagnosis::sfdi {
namespace {

int validated_decimation(int d) {
  if (d < 1) throw std::invalid_argument("SfdiDiagnoser.decimation: expected >= 1");
  return d;
}

}  // namespace

SfdiDiagnoser::SfdiDiagnoser(Params params)
    : observer_(std::move(params.observer)), decimator_(validated_decimation(params.decimation)) {
  DiagnoserNames n = names(params);
  targets_ = std::move(n.targets);
  signals_ = std::move(n.signals);
}

DiagnoserNames SfdiDiagnoser::names(const Params& /*params*/) {
  DiagnoserNames n;
  // The simulator's sensor channel names, in the y order of SFDI Eq. (5).
  n.targets = {"airspeed", "alpha", "beta", "p", "q", "r", "ax", "ay", "az"};
  for (const char* group : {"weighted", "residual", "filtered"}) {
    for (const std::string& c : n.targets) n.signals.push_back(std::string(group) + "." + c);
  }
  // The observer's state estimate, to compare with the plant's truth (aircraft_state.csv).
  for (const char* x :
       {"u_mps", "v_mps", "w_mps", "p_radps", "q_radps", "r_radps", "roll_rad", "pitch_rad"}) {
    n.signals.push_back(std::string("x_hat.") + x);
  }
  for (const char* s : {"threshold", "armed", "valid", "diverged"}) n.signals.emplace_back(s);
  return n;
}

void SfdiDiagnoser::step(const Observation& in, Verdict& out) {
  SfdiObserver::Input sample;
  sample.y_m << in.airspeed_mps, in.alpha_rad, in.beta_rad, in.gyro_B_radps, in.accel_B_mps2;
  sample.attitude_rad = in.euler_rad.head<2>();  // roll, pitch (attitude aiding)
  sample.heading_rad = in.euler_rad[2];          // yaw (heading aiding)
  if (in.has_deflections) {
    sample.deflection_rad = in.deflection_rad;
    sample.throttle = in.throttle;
  }  // else: an empty deflection vector, which makes that observer step invalid (state held)
  if (decimator_.add(sample)) observer_.step(decimator_.output());
  fill(out);
}

void SfdiDiagnoser::fill(Verdict& out) const {
  const SfdiObserver::Output& o = observer_.output();
  out.fault_detected = o.fault_detected;
  out.isolated = o.isolated;
  out.under_test = -1;
  out.excite_surface = -1;
  out.excitation_rad = 0.0;
  out.signals.resize(signals_.size());
  std::size_t j = 0;
  for (const OutputVector* x : {&o.weighted, &o.residual, &o.filtered}) {
    for (int i = 0; i < kOutputs; ++i) out.signals[j++] = (*x)[i];
  }
  const ObserverState& x = observer_.state_estimate();
  for (int i = 0; i < kObserverStates; ++i) out.signals[j++] = x[i];
  out.signals[j++] = observer_.params().threshold;
  out.signals[j++] = armed() ? 1.0 : 0.0;
  out.signals[j++] = o.valid ? 1.0 : 0.0;
  out.signals[j++] = o.diverged ? 1.0 : 0.0;
}

}  // namespace fdisim::diagnosis::sfdi
