// SPDX-License-Identifier: MIT
// Tool, not a test: the closed loop's answer to a surface's excitation against frequency (README,
// SMAC-FDI, "The yaw loop"). The loop of smac_loop.h at 30 m/s with Table 1 noise; from t = 20 s
// delta_s = A sin(omega t) (A = 2 deg) is forced on one surface, healthy, and again with the
// surface stuck at its trim angle. Over [24, 60) s (whole periods) the flight controller's
// command of that surface delta_c is fitted with mean + a sin + b cos at the excitation
// frequency, at the diagnoser's 50 Hz, as the AHE sees it (Eq. 17). Printed per frequency (mean
// over seeds, min/max of the gain): the command's reaction as gain |C/S| and phase arg(C/S) [deg]
// (-180 = the opposite phase the AHE's delay looks for), the delay that puts delta_s(k - lambda)
// in opposite phase [diagnoser steps], the rest of the command (standard deviation after the
// fit) [deg], and the ratio reaction / rest (how much of the AHE's signal is the reaction).
//   smac_fdi_yaw_response [seeds] ['{gains}'] [surface (4 = rudder)] [freq_hz ...]
// e.g. smac_fdi_yaw_response 3 '{k_lateral_accel: 0.03, k_yaw_rate: 0.05, tau_lateral_accel_s:
// 0.05}'
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "config/autopilot_gains_file.h"
#include "numerics/units.h"
#include "smac_loop.h"

namespace {

using namespace fdisim;

struct Fit {
  std::complex<double> c;  ///< delta_c's phasor at omega [rad]
  std::complex<double> s;  ///< delta_s's phasor at omega [rad]
  double rest_sd_rad = 0.0;
};

Fit fly(const control::AutopilotGains& gains, int surface, bool stuck, double f_hz,
        std::uint64_t seed) {
  testing::SmacLoopSetup setup;
  setup.seed = seed;
  setup.autopilot_gains = gains;
  if (stuck) testing::stick_at_trim(setup, surface);
  testing::SmacLoop loop(setup);
  const double A = 2.0 * testing::kPi / 180.0, w = 2.0 * testing::kPi * f_hz, dt = 0.02;
  model::SurfaceVector ex = model::SurfaceVector::Zero(5);
  std::vector<double> t, c, s;
  std::int64_t n = 0;
  const double t_end = 24.0 + std::floor(36.0 * f_hz) / f_hz;  // whole periods
  for (std::int64_t k = 1; k <= 60 * 200; ++k) {
    loop.step(&ex);
    if (!loop.fdi_stepped()) continue;
    // As SmacFdi does: delta_s(k) computed at the diagnoser step, sent from the next base step.
    ex[surface] = loop.t_s() >= 20.0 ? A * std::sin(w * static_cast<double>(n++) * dt) : 0.0;
    if (loop.t_s() >= 24.0 && loop.t_s() < t_end - 1e-9) {
      t.push_back(loop.t_s());
      c.push_back(loop.command().command_rad[surface]);
      s.push_back(ex[surface]);
    }
  }
  Fit fit;
  const double N = static_cast<double>(c.size());
  double mean = 0.0;
  for (double v : c) mean += v / N;
  for (std::size_t j = 0; j < c.size(); ++j) {
    const std::complex<double> e = std::polar(2.0 / N, -w * t[j]);
    fit.c += (c[j] - mean) * e;
    fit.s += s[j] * e;
  }
  double ss = 0.0;
  for (std::size_t j = 0; j < c.size(); ++j) {
    const double model = mean + std::real(fit.c * std::polar(1.0, w * t[j]));
    ss += (c[j] - model) * (c[j] - model);
  }
  fit.rest_sd_rad = std::sqrt(ss / N);
  return fit;
}

}  // namespace

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 3;
  control::AutopilotGains gains;
  if (argc > 2) {
    const YAML::Node node = YAML::Load(argv[2]);
    config::MapReader m = config::Value(node, node.Mark(), "argv", "gains").as_map();
    config::read_autopilot_gains(m, gains);
  }
  const int surface = argc > 3 ? std::atoi(argv[3]) : 4;
  std::vector<double> freqs;
  for (int a = 4; a < argc; ++a) freqs.push_back(std::atof(argv[a]));
  if (freqs.empty()) freqs = {0.3, 0.5, 0.7, 1.0, 1.25, 1.5, 2.0, 2.5, 3.0};
  using fdisim::numerics::kPi;
  using fdisim::numerics::kRadToDeg;
  std::printf("surface %d, A = 2 deg, %d seed(s); gain = |C/S|, phase = arg(C/S)\n", surface,
              seeds);
  std::printf(
      "%6s | healthy gain (min-max)   phase  lambda  rest sd | ratio | stuck gain  rest sd\n",
      "f [Hz]");
  for (double f : freqs) {
    double g_mean = 0.0, g_min = 1e9, g_max = 0.0, rest = 0.0, sg = 0.0, srest = 0.0;
    std::complex<double> h_sum;
    for (int seed = 1; seed <= seeds; ++seed) {
      const Fit h = fly(gains, surface, false, f, static_cast<std::uint64_t>(seed));
      const Fit st = fly(gains, surface, true, f, static_cast<std::uint64_t>(seed));
      const std::complex<double> H = h.c / h.s;
      const double g = std::abs(H);
      g_mean += g / seeds;
      g_min = std::min(g_min, g);
      g_max = std::max(g_max, g);
      h_sum += H;
      rest += h.rest_sd_rad * kRadToDeg / seeds;
      sg += std::abs(st.c / st.s) / seeds;
      srest += st.rest_sd_rad * kRadToDeg / seeds;
    }
    const double phase_deg = std::arg(h_sum) * kRadToDeg;
    // delta_s(k - lambda) lags delta_s by lambda steps; opposite to C: -lambda w dt = phase + 180
    double lag_deg = -(phase_deg + 180.0);
    while (lag_deg < 0.0) lag_deg += 360.0;
    const double lambda = lag_deg / (360.0 * f * 0.02);
    std::printf("%6.2f | %5.2f (%5.2f-%5.2f)   %6.1f  %5.1f   %5.2f   | %5.2f | %5.2f      %5.2f\n",
                f, g_mean, g_min, g_max, phase_deg, lambda, rest,
                g_mean * 2.0 / std::sqrt(2.0) / rest, sg, srest);
  }
  return 0;
}
