// SPDX-License-Identifier: MIT
// Scratch program, not a test: what SMAC-FDI's actuator health evaluator will see of this
// autopilot. Superimposes delta_s = A sin(2 pi f t) (SMAC-FDI Eq. 14, A = 2 deg, f = 1 Hz,
// Remark 2) on one surface's command of the healthy aircraft, samples at 50 Hz (the
// SMAC-FDI rate) and prints, for every surface, the amplitude of its command response at f
// and the lag (in 20 ms samples) that puts delta_s(k - lambda) in opposite phase with
// [delta_c - mean] of the excited surface (Eq. 17). Also prints the closed-loop envelopes and
// the cost of one Autopilot::step.
//
//   cmake --build BUILD --target autopilot_excitation_lag &&
//   BUILD/tests/control/autopilot_excitation_lag
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "closed_loop_harness.h"
#include "numerics/units.h"

namespace {

using namespace fdisim;
using fdisim::numerics::kDegToRad;
using fdisim::numerics::kPi;

// Fourier coefficient of x at frequency f over whole periods: x ~ a sin + b cos.
struct Harmonic {
  double sin_coef = 0.0, cos_coef = 0.0;
  double amplitude() const { return std::hypot(sin_coef, cos_coef); }
  /// Phase of x relative to sin(w t) [rad], in (-pi, pi].
  double phase() const { return std::atan2(cos_coef, sin_coef); }
};

Harmonic harmonic(const std::vector<double>& x, const std::vector<double>& t, double f_hz) {
  Harmonic h;
  for (std::size_t i = 0; i < x.size(); ++i) {
    h.sin_coef += x[i] * std::sin(2.0 * kPi * f_hz * t[i]);
    h.cos_coef += x[i] * std::cos(2.0 * kPi * f_hz * t[i]);
  }
  h.sin_coef *= 2.0 / static_cast<double>(x.size());
  h.cos_coef *= 2.0 / static_cast<double>(x.size());
  return h;
}

void excitation_lag(bool noise) {
  const double amplitude_rad = 2.0 * kDegToRad;
  const double f_hz = 1.0;
  const std::int64_t steps_per_s = 200;
  const std::int64_t divider = 4;  // 200 Hz base rate -> 50 Hz SMAC-FDI samples
  const char* names[] = {"aileron1", "aileron2", "elevator1", "elevator2", "rudder"};
  std::printf(
      "\nExcitation %.0f deg sin(2 pi %.0f t) on one surface from 20 s, 40 s analysed, %s\n",
      amplitude_rad / kDegToRad, f_hz, noise ? "sensor noise on" : "no noise");
  std::printf(
      "%-10s | response amplitude per surface [deg] (phase vs delta_s [deg])      | "
      "lambda [20 ms]  |delta_s(k-l)+dc| residual\n",
      "excited");
  for (int excited = 0; excited < 5; ++excited) {
    testing::ClosedLoopSetup setup;
    setup.noise = noise;
    testing::ClosedLoop loop(setup);
    model::SurfaceVector excitation = model::SurfaceVector::Zero(5);
    std::vector<std::vector<double>> commands(5);
    std::vector<double> excitation_samples, t_samples;
    const std::int64_t start = 20 * steps_per_s, end = 60 * steps_per_s;
    for (std::int64_t k = 1; k <= end; ++k) {
      // The plant at step k receives the command of step k-1 plus delta_s(t_{k-1}).
      const double t_s = static_cast<double>(k - 1 - start) / static_cast<double>(steps_per_s);
      excitation[excited] =
          (k - 1 >= start) ? amplitude_rad * std::sin(2.0 * kPi * f_hz * t_s) : 0.0;
      loop.step(&excitation);
      // Sample at 50 Hz after 2 s of settling: command of step k (autopilot's delta_c) and the
      // excitation that went with the same step's command.
      if (k >= start + 2 * steps_per_s && k % divider == 0) {
        const double t_k = static_cast<double>(k - start) / static_cast<double>(steps_per_s);
        for (int i = 0; i < 5; ++i)
          commands[static_cast<std::size_t>(i)].push_back(loop.command().command_rad[i]);
        excitation_samples.push_back(amplitude_rad * std::sin(2.0 * kPi * f_hz * t_k));
        t_samples.push_back(t_k);
      }
    }
    // Remove the means (the AHE's delta_c bar).
    for (auto& c : commands) {
      double mean = 0.0;
      for (double v : c) mean += v;
      mean /= static_cast<double>(c.size());
      for (double& v : c) v -= mean;
    }
    std::printf("%-10s |", names[excited]);
    for (int i = 0; i < 5; ++i) {
      const Harmonic h = harmonic(commands[static_cast<std::size_t>(i)], t_samples, f_hz);
      std::printf(" %.2f(%4.0f)", h.amplitude() / kDegToRad, h.phase() / kDegToRad);
    }
    // Best lambda: minimise the mean |delta_s(k - lambda) + [delta_c - mean](k)| (Eq. 17).
    const auto& own = commands[static_cast<std::size_t>(excited)];
    int best_lambda = 0;
    double best = 1e9;
    for (int lambda = 0; lambda <= 50; ++lambda) {
      double sum = 0.0;
      int count = 0;
      for (std::size_t j = static_cast<std::size_t>(lambda); j < own.size(); ++j) {
        sum += std::abs(excitation_samples[j - static_cast<std::size_t>(lambda)] + own[j]);
        ++count;
      }
      const double mean_abs = sum / count;
      if (mean_abs < best) {
        best = mean_abs;
        best_lambda = lambda;
      }
    }
    const Harmonic h = harmonic(own, t_samples, f_hz);
    // delta_c ~ -g A sin(w t - w tau): tau from the phase relative to -sin.
    double lag_rad = -(h.phase() - kPi);
    while (lag_rad < 0.0) lag_rad += 2.0 * kPi;
    while (lag_rad >= 2.0 * kPi) lag_rad -= 2.0 * kPi;
    const double lag_samples = lag_rad / (2.0 * kPi * f_hz) * 50.0;
    std::printf(" | %2d (phase %.1f) | %.4f rad (2A/pi = %.4f)\n", best_lambda, lag_samples, best,
                2.0 * amplitude_rad / kPi);
  }
}

void envelopes() {
  std::printf("Closed-loop envelopes (noise on, seed 1; window after the transient)\n");
  {
    testing::ClosedLoopSetup setup;
    testing::ClosedLoop loop(setup);
    const auto e = testing::fly(loop, 60000, 4000, 30.0, 100.0);
    std::printf("  healthy 300 s, from 20 s: alt %.3f m, V %.3f m/s, bank %.2f deg, departed %d\n",
                e.max_altitude_error_m, e.max_airspeed_error_mps, e.max_bank_rad / kDegToRad,
                e.departed);
  }
  const char* names[] = {"aileron1", "aileron2", "elevator1", "elevator2", "rudder"};
  for (double angle_deg : {2.0, -1.0}) {
    for (int s = 0; s < 5; ++s) {
      testing::ClosedLoopSetup setup;
      setup.faults.push_back({s, angle_deg * kDegToRad, 2000, INT64_MAX});
      testing::ClosedLoop loop(setup);
      // Whole flight, then the window 20 s after the fault.
      const auto all = testing::fly(loop, 6000, 2000, 30.0, 100.0);
      const auto late = testing::fly(loop, 12000, 0, 30.0, 100.0);
      std::printf(
          "  %-9s %+.0f deg: transient alt %.3f m V %.3f m/s bank %.2f deg | after 30 s: "
          "alt %.3f m V %.3f m/s bank %.2f deg | cmd",
          names[s], angle_deg, all.max_altitude_error_m, all.max_airspeed_error_mps,
          all.max_bank_rad / kDegToRad, late.max_altitude_error_m, late.max_airspeed_error_mps,
          late.max_bank_rad / kDegToRad);
      for (int i = 0; i < 5; ++i) std::printf(" %.2f", loop.command().command_rad[i] / kDegToRad);
      std::printf(" deg, beta %.2f deg, departed %d\n", loop.truth().air.beta_rad / kDegToRad,
                  all.departed || late.departed);
    }
  }
}

void step_cost() {
  testing::ClosedLoopSetup setup;
  testing::ClosedLoop loop(setup);
  // Record measurements of a real flight, then time the autopilot alone on them.
  control::Autopilot ap = loop.autopilot();
  std::vector<control::AutopilotMeasurement> ys;
  plant::SensorSuite sensors(plant::SensorSuite::Params{true, model::SensorNoise{}, 7});
  for (int k = 0; k < 20000; ++k) ys.push_back(testing::measurement_of(sensors.step(loop.step())));
  double sink = 0.0;
  const int repeats = 50;
  const auto t0 = std::chrono::steady_clock::now();
  for (int r = 0; r < repeats; ++r) {
    for (const auto& y : ys) sink += ap.step(y).command_rad[0];
  }
  const auto t1 = std::chrono::steady_clock::now();
  const double ns = std::chrono::duration<double, std::nano>(t1 - t0).count() /
                    (static_cast<double>(repeats) * static_cast<double>(ys.size()));
  std::printf("\nAutopilot::step: %.1f ns per step (sink %g)\n", ns, sink);
}

void noise_on_commands() {
  testing::ClosedLoopSetup setup;
  testing::ClosedLoop loop(setup);
  std::vector<double> sum(6, 0.0), sum2(6, 0.0), maxstep(6, 0.0);
  double prev_throttle = loop.command().throttle_cmd;
  int n = 0;
  for (int k = 0; k < 60000; ++k) {
    loop.step();
    if (k < 4000) {
      prev_throttle = loop.command().throttle_cmd;
      continue;
    }
    for (int i = 0; i < 5; ++i) {
      const double v = loop.command().command_rad[i];
      sum[static_cast<std::size_t>(i)] += v;
      sum2[static_cast<std::size_t>(i)] += v * v;
    }
    const double th = loop.command().throttle_cmd;
    sum[5] += th;
    sum2[5] += th * th;
    maxstep[5] = std::max(maxstep[5], std::abs(th - prev_throttle));
    prev_throttle = th;
    ++n;
  }
  std::printf("\nCommand noise, healthy, noise on (std dev): ");
  for (int i = 0; i < 5; ++i) {
    const double m = sum[static_cast<std::size_t>(i)] / n;
    std::printf("%.3f ", std::sqrt(sum2[static_cast<std::size_t>(i)] / n - m * m) / kDegToRad);
  }
  const double m = sum[5] / n;
  std::printf("deg; throttle %.4f, largest per-step change %.5f\n", std::sqrt(sum2[5] / n - m * m),
              maxstep[5]);
  const auto& tr = loop.trim();
  std::printf("Trim: alpha %.3f deg, throttle %.3f, deflections", tr.alpha_rad / kDegToRad,
              tr.throttle);
  for (int i = 0; i < 5; ++i) std::printf(" %.3f", tr.deflection_rad[i] / kDegToRad);
  std::printf(" deg\n");
}

}  // namespace

int main() {
  envelopes();
  noise_on_commands();
  step_cost();
  excitation_lag(false);
  excitation_lag(true);
  return 0;
}
