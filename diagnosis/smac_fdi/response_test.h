// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

#include "fields/field.h"

namespace fdisim::diagnosis::smac_fdi {

/// Rate-response health test (ours, issue 20; not in the paper). Sec. 3.4's premise is that an
/// excited healthy surface moves the aircraft and a stuck one does not; Eq. (17) reads that
/// through the flight controller's command, and only when the loop's answer cancels the
/// excitation in phase. With a rate damper the answer is in quadrature, and with the partner
/// stuck it is larger (the loop has half its authority) while the command still slews after
/// the fault: the healthy partner's Lambda then reads above a stuck surface's
/// (docs/schemes/smac-fdi.md, "Why the healthy partner was declared"). This block measures the
/// premise itself: the tested axis's measured rate, high-passed (x - LP_hp(x)), demodulated
/// against the excitation's phase over a sliding window, as the amplitude a of its component
/// at omega, divided by the amplitude the model expects of the excitation alone, open loop:
///   rho = a / (A g),  g = |B_i| / |j omega - F_aa|  (derived: the axis's one-state response
///   to B_i delta_s at omega, B_i = df_a/ddelta_i, F_aa = df_a/domega_a of Eq. (1))
/// corrected for the high-pass's gain at omega. A stuck surface reads rho ~ 0 (noise), a
/// healthy one the loop's share of the open-loop response (more with its partner stuck).
/// `se` is rho's standard error from the window's own spread (white-noise formula: the
/// component estimates have sd sigma sqrt(2/N)), so turbulence widens it: the isolator
/// decides only when rho +- k se is clear of its boundary (fault_isolator.h).
/// Two windows from one ring: `window_s` for the test, `short_window_s` for the recovery of a
/// declared surface. restart() empties both (a new surface, or a new phase of the search).
class ResponseTest {
 public:
  struct Params {
    double dt_s = 0.02;  ///< [s], > 0
    double highpass_hz =
        0.5;                ///< cut-off of the mean tracker removed before demodulating [Hz], > 0
    double window_s = 1.0;  ///< window of the test estimate [s], > 0
    double short_window_s = 1.0;  ///< window of the recovery estimate [s], (0, window_s]
  };

  struct Input {
    bool active = false;  ///< a surface is excited; false empties the windows
    Eigen::Vector3d rates_radps = Eigen::Vector3d::Zero();  ///< measured p, q, r [rad/s]
    int axis = 0;                                           ///< the tested surface's axis, 0..2
    double phase_rad = 0.0;                                 ///< omega t of the excitation [rad]
    double omega_radps = 0.0;                               ///< its omega [rad/s], > 0 when active
    double expected_radps = 0.0;  ///< A g, the expected open-loop amplitude [rad/s]
  };

  struct Estimate {
    double rho = 0.0;  ///< a / (A g) [-]
    double se = 0.0;   ///< its standard error [-]
    int samples = 0;   ///< in the window
  };

  struct Output {
    Estimate test;      ///< over min(samples since restart, window_s)
    Estimate recovery;  ///< over min(samples since restart, short_window_s)
  };

  explicit ResponseTest(const Params& params);  // validates; throws std::invalid_argument

  Output step(const Input& in);
  void restart();

  const Params& params() const { return params_; }

 private:
  struct Sample {
    double s = 0.0, c = 0.0, xx = 0.0, e = 0.0;  ///< x sin, x cos, x^2, expected amplitude
  };
  Estimate estimate(const Sample& sum, int n, double omega) const;

  Params params_;
  int long_n_ = 0, short_n_ = 0;  ///< window lengths in steps
  std::vector<Sample> ring_;
  int head_ = 0, count_ = 0;
  Sample long_sum_, short_sum_;
  Eigen::Vector3d mean_ = Eigen::Vector3d::Zero();  ///< every axis tracked, always
  bool seeded_ = false;
  double hp_alpha_ = 0.0;
};

template <class V>
void visit_fields(V& v, ResponseTest::Params& p) {
  using fields::positive;
  v.field({"response_highpass_hz", "Hz", "response test: mean tracker removed from the rate",
           positive()},
          p.highpass_hz);
  v.field({"response_window_s", "s", "response test: longest window of a test", positive()},
          p.window_s);
  v.field({"response_short_window_s", "s",
           "response test: window that sees a declared surface answer again", positive()},
          p.short_window_s);
}

}  // namespace fdisim::diagnosis::smac_fdi
