// SPDX-License-Identifier: MIT
// Finds the AHE delay lambda of every surface experimentally (SMAC-FDI Sec. 3.4: "the delay
// lambda is determined experimentally"), and what Lambda_i (Eq. 17) then is for a healthy and
// for a failed (stuck) excited surface, watching the surface's own command (the paper's), with
// the AHE filters of the default params.
//
// Method: the closed loop of smac_loop.h at 30 m/s with Table 1 noise; from t = 20 s the
// excitation delta_s = A sin(omega t) (Eq. 14, Remark 2) is forced on one surface (the
// diagnoser's own excitation is not used); delta_c of every surface and delta_s are recorded at
// the diagnoser's 50 Hz. Offline, the real ActuatorHealthEvaluator runs over the record for
// every lambda in 1..40; lambda is the one with the smallest mean Lambda over [24, 60] s on the
// healthy surface. The failed case repeats the run with the surface stuck at its trim angle.
//
//   cmake --build build --target smac_fdi_lambda
//   build/tests/diagnosis/smac_fdi/smac_fdi_lambda [seeds] [f_i3_hz] [search_gain 0|1|2]
//   ['{gains}']
//       [gain_min (1)] [excitation_frequency_hz (1)] [surface (-1 = all)] [rectified|coherent]
// ('{gains}': the autopilot's, as a scenario's components.autopilot.gains map; the frequency is
// the excitation's, e.g. a group's own excitation_frequency_hz)
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "config/autopilot_gains_file.h"
#include "smac_loop.h"

namespace {

using namespace fdisim;
using diagnosis::smac_fdi::ActuatorHealthEvaluator;

struct Record {
  std::vector<model::SurfaceVector> command, excitation, reference_sin, reference_cos;
  std::vector<double> t_s;
};

control::AutopilotGains g_gains;  // the loop's gains (argv[4]); defaults: autopilot.h
double g_gain_min = 1.0;          // the gain search's lower end (argv[5]; steps 0.05 below 1)
double g_frequency_hz = 1.0;      // the excitation's frequency (argv[6]; Remark 2: 1 Hz)
// The AHE's detector (argv[8]): Eq. (17)'s rectifier or the coherent option.
ActuatorHealthEvaluator::Detector g_detector = ActuatorHealthEvaluator::Detector::rectified;

Record fly(int surface, bool stuck, std::uint64_t seed) {
  testing::SmacLoopSetup setup;
  setup.seed = seed;
  setup.autopilot_gains = g_gains;
  if (stuck) testing::stick_at_trim(setup, surface);
  testing::SmacLoop loop(setup);
  const double A = 2.0 * testing::kPi / 180.0, w = 2.0 * testing::kPi * g_frequency_hz;
  model::SurfaceVector ex = model::SurfaceVector::Zero(5);
  Record r;
  std::int64_t n = 0;  // diagnoser steps into the excitation
  for (std::int64_t k = 1; k <= 60 * 200; ++k) {
    loop.step(&ex);
    if (!loop.fdi_stepped()) continue;
    // As SmacFdi does: delta_s(k) is computed at the diagnoser step, sent from the next step.
    model::SurfaceVector s = model::SurfaceVector::Zero(5), c = s;
    if (loop.t_s() >= 20.0) {
      const double phase = w * static_cast<double>(n++) * 0.02;
      ex[surface] = A * std::sin(phase);
      s[surface] = std::sin(phase);
      c[surface] = std::cos(phase);
    }
    r.command.push_back(loop.fdi_command());
    r.excitation.push_back(ex);
    r.reference_sin.push_back(s);
    r.reference_cos.push_back(c);
    r.t_s.push_back(loop.t_s());
  }
  return r;
}

struct LambdaStats {
  double mean = 0.0, max = 0.0, min = 1e9, early_max = 0.0;
};

double g_f3_hz = 0.5;

LambdaStats evaluate(const Record& r, int surface, int lambda, double gain = 1.0) {
  diagnosis::smac_fdi::ControllerTuning tuning;
  // `gain` is the channel's whole signal gain (GroupTuning::signal_gain), not a factor on the
  // default tuning's (the rudder's 2.5): what the tool prints is what a scenario sets. Until
  // 2026-12-14 it was a factor, and the rudder gains of smac-fdi-paper-yaw(-stiff) were
  // copied as if whole: those scenarios flew 1/2.5 of the gain their tuning had measured.
  tuning.aileron.signal_gain = tuning.elevator.signal_gain = tuning.rudder.signal_gain = 1.0;
  auto p = diagnosis::smac_fdi::smac_fdi_params(testing::smac_aircraft(), tuning).health;
  p.f3_hz = g_f3_hz;
  auto& ch = p.channels[static_cast<std::size_t>(surface)];
  ch.lambda_steps = lambda;
  ch.weights *= gain;
  ch.detector = g_detector;
  ActuatorHealthEvaluator ahe(p);
  LambdaStats s;
  int count = 0;
  for (std::size_t j = 0; j < r.t_s.size(); ++j) {
    const double L =
        ahe.step({r.command[j], r.excitation[j], r.reference_sin[j], r.reference_cos[j]})
            .lambda_rad[surface];
    if (r.t_s[j] >= 20.6 && r.t_s[j] < 24.0) s.early_max = std::max(s.early_max, L);
    if (r.t_s[j] < 24.0) continue;
    s.mean += L;
    s.max = std::max(s.max, L);
    s.min = std::min(s.min, L);
    ++count;
  }
  s.mean /= count;
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 1;
  if (argc > 2) g_f3_hz = std::atof(argv[2]);
  // 1: lambda and gain by the best healthy/failed ratio of the means; 2: of healthy max over
  // failed min (the margin a threshold has)
  const bool search_gain = argc > 3 && std::atoi(argv[3]) != 0;
  const bool by_extremes = argc > 3 && std::atoi(argv[3]) == 2;
  if (argc > 4) {  // the autopilot gains as a scenario's components.autopilot.gains map
    const YAML::Node node = YAML::Load(argv[4]);
    config::MapReader gains = config::Value(node, node.Mark(), "argv", "gains").as_map();
    config::read_autopilot_gains(gains, g_gains);
  }
  if (argc > 5) g_gain_min = std::atof(argv[5]);
  if (argc > 6) g_frequency_hz = std::atof(argv[6]);
  const int only = argc > 7 ? std::atoi(argv[7]) : -1;
  if (argc > 8 && std::string(argv[8]) == "coherent") {
    g_detector = ActuatorHealthEvaluator::Detector::coherent;
  }
  const char* names[] = {"aileron1", "aileron2", "elevator1", "elevator2", "rudder"};
  {
    // The watched signal is the surface's own command (Eq. 17); the group-equivalent signal
    // was removed (docs/schemes/smac-fdi.md, "Experimental options").
    std::printf(
        "\nAHE signal: own command (paper), %s detector (A = 2 deg, %.2f Hz, f_i3 %.2f Hz; "
        "Lambda over [24, 60] s, early = max over [20.6, 24) s; %d seed(s))\n",
        g_detector == ActuatorHealthEvaluator::Detector::coherent ? "coherent"
                                                                  : "rectified (Eq. 17)",
        g_frequency_hz, g_f3_hz, seeds);
    std::printf("%-10s %6s %5s | healthy mean  max   early | failed mean  min   | midpoint\n",
                "surface", "lambda", "gain");
    for (int s = 0; s < 5; ++s) {
      if (only >= 0 && s != only) continue;
      std::vector<Record> healthy, failed;
      for (int seed = 1; seed <= seeds; ++seed) {
        healthy.push_back(fly(s, false, static_cast<std::uint64_t>(seed)));
        failed.push_back(fly(s, true, static_cast<std::uint64_t>(seed)));
      }
      // lambda: the smallest healthy mean Lambda (the paper's opposite-phase condition).
      // With search_gain, the gain on the watched signal too, by the best healthy/failed ratio.
      int best = 1;
      double best_gain = 1.0, best_score = 1e9;
      for (int lambda = 1; lambda <= 40; ++lambda) {
        for (double gain = search_gain ? g_gain_min : 1.0; gain <= (search_gain ? 4.01 : 1.0);
             gain += gain < 0.999 ? 0.05 : 0.25) {
          double h = 0.0, f = 0.0, h_max = 0.0, f_min = 1e9;
          for (const Record& r : healthy) {
            const LambdaStats a = evaluate(r, s, lambda, gain);
            h += a.mean;
            h_max = std::max(h_max, a.max);
          }
          if (search_gain) {
            for (const Record& r : failed) {
              const LambdaStats b = evaluate(r, s, lambda, gain);
              f += b.mean;
              f_min = std::min(f_min, b.min);
            }
          }
          const double score = !search_gain ? h : by_extremes ? h_max / f_min : h / f;
          if (score < best_score) {
            best_score = score;
            best = lambda;
            best_gain = gain;
          }
        }
      }
      LambdaStats h{0.0, 0.0, 1e9, 0.0}, f{0.0, 0.0, 1e9, 0.0};
      for (std::size_t i = 0; i < healthy.size(); ++i) {
        const LambdaStats a = evaluate(healthy[i], s, best, best_gain);
        const LambdaStats b = evaluate(failed[i], s, best, best_gain);
        h.mean += a.mean / seeds;
        h.max = std::max(h.max, a.max);
        h.early_max = std::max(h.early_max, a.early_max);
        f.mean += b.mean / seeds;
        f.min = std::min(f.min, b.min);
      }
      std::printf("%-10s %6d %5.2f | %.4f  %.4f  %.4f | %.4f  %.4f | %.4f\n", names[s], best,
                  best_gain, h.mean, h.max, h.early_max, f.mean, f.min, 0.5 * (h.max + f.min));
    }
  }
  return 0;
}
