// SPDX-License-Identifier: MIT
// Tool, not a test: what the actuator health evaluation sees while one surface is excited in
// turbulence (issue 5, phase 4). The closed loop of smac_loop.h (30 m/s, Table 1 noise,
// autopilot at 200 Hz, 50 Hz diagnoser rate) with the Dryden turbulence of smac-fdi-wind
// (W20 18.1 m/s) or calm air; from t = 20 s the excitation A sin(omega t) (Eq. 14, Remark 2)
// is forced on one surface for 40 s, the surface healthy, stuck at its trim angle, or healthy
// with its group partner stuck (all from t = 1 s). Per case, over seeds:
//  - the paper's AHE: Lambda_i (Eq. 17, the kind's lambda/f_i3 and thresholds) over
//    [21, 60] s: mean, and the fraction of samples above its threshold;
//  - the excitation's footprint per 1 s block (lock-in at omega): the group axis' measured
//    rate |Z(y)|/A [rad/s per rad], and the command of the surface, -Re(Z(c_i)/Z(delta_s))
//    (the loop's in-phase reaction; 0 = none), mean and std over blocks;
//  - the lock-in evaluator (lock_in_health_evaluator.h, defaults or as given): the missing
//    fraction phi^ of fresh tests started every 4 s from 20 s, with their verdict and the time
//    to it (tests undecided after `test_s` counted as undecided).
//   smac_fdi_lockin_probe [seeds=5] [wind 0|1=1] [z=3] [min_blocks=3] [max_blocks=8] [test_s=10]
//   [partner_ridge=0.05]
//                         [amplitude_deg=2] [frequency_hz=1]
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "smac_loop.h"

namespace {

using namespace fdisim;
namespace sf = diagnosis::smac_fdi;

double kA = 2.0 * testing::kPi / 180.0;  // Remark 2; argv[8] [deg]
double kW = 2.0 * testing::kPi;          // Remark 2; argv[9] [Hz]
const char* kNames[] = {"aileron1", "aileron2", "elevator1", "elevator2", "rudder"};
constexpr int kAxis[] = {0, 0, 1, 1, 2};
constexpr int kPartner[] = {1, 0, 3, 2, -1};

enum class Case { healthy, stuck, partner_stuck };

struct Sample {
  double t_s;
  model::SurfaceVector command, excitation;
  sf::LockInHealthEvaluator::Input lock_in;
  double gyro_axis;
};

std::vector<Sample> fly(int surface, Case c, std::uint64_t seed, bool wind) {
  testing::SmacLoopSetup setup;
  setup.seed = seed;
  if (wind) setup.wind = testing::dryden_wind();
  const int stuck =
      c == Case::stuck ? surface : (c == Case::partner_stuck ? kPartner[surface] : -1);
  if (stuck >= 0) {
    plant::SurfaceFault f;
    f.surface = stuck;
    f.angle_rad = testing::SmacLoop(setup).truth().deflection_rad[stuck];
    f.start_step = 200;
    setup.faults.push_back(f);
  }
  testing::SmacLoop loop(setup);
  model::SurfaceVector ex = model::SurfaceVector::Zero(5);
  std::vector<Sample> out;
  std::int64_t n = 0;
  Eigen::Vector3d prev_gyro = loop.readings().gyro_B_radps;
  sf::AirInput prev_air = loop.fdi().residual_generator().state().air_filtered;
  model::SurfaceVector prev_u = loop.fdi_command();
  for (std::int64_t k = 1; k <= 60 * 200; ++k) {
    loop.step(&ex);
    if (!loop.fdi_stepped()) continue;
    const Eigen::Vector3d gyro = loop.readings().gyro_B_radps;
    Sample s;
    s.t_s = loop.t_s();
    std::vector<int> partners;
    if (kPartner[surface] >= 0) partners.push_back(kPartner[surface]);
    s.lock_in = sf::lock_in_sample(loop.fdi().residual_generator().model(), 0.02, surface,
                                   kAxis[surface], partners, prev_gyro, prev_air, prev_u, gyro);
    // As SmacFdi does: delta_s(k) is computed at the diagnoser step, sent from the next step.
    ex[surface] = loop.t_s() >= 20.0 ? kA * std::sin(kW * static_cast<double>(n++) * 0.02) : 0.0;
    s.command = loop.fdi_command();
    s.excitation = ex;
    s.gyro_axis = gyro[kAxis[surface]];
    out.push_back(s);
    prev_gyro = gyro;
    prev_air = loop.fdi().residual_generator().state().air_filtered;
    prev_u = loop.fdi_command() + ex;
  }
  return out;
}

std::complex<double> lockin(const std::vector<double>& x, const std::vector<double>& t) {
  double mean = 0.0;
  for (double v : x) mean += v / static_cast<double>(x.size());
  std::complex<double> z(0.0, 0.0);
  for (std::size_t i = 0; i < x.size(); ++i) z += (x[i] - mean) * std::polar(1.0, -kW * t[i]);
  return z * (2.0 / static_cast<double>(x.size()));
}

struct Stats {
  std::vector<double> v;
  void add(double x) { v.push_back(x); }
  double mean() const {
    double s = 0.0;
    for (double x : v) s += x;
    return v.empty() ? 0.0 : s / static_cast<double>(v.size());
  }
  double sd() const {
    const double m = mean();
    double s = 0.0;
    for (double x : v) s += (x - m) * (x - m);
    return v.size() < 2 ? 0.0 : std::sqrt(s / static_cast<double>(v.size() - 1));
  }
  double min() const { return v.empty() ? 0.0 : *std::min_element(v.begin(), v.end()); }
  double max() const { return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end()); }
};

}  // namespace

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 5;
  const bool wind = argc > 2 ? std::atoi(argv[2]) != 0 : true;
  sf::LockInHealthEvaluator::Params lp;
  if (argc > 3) lp.z = std::atof(argv[3]);
  if (argc > 4) lp.min_blocks = std::atoi(argv[4]);
  if (argc > 5) lp.max_blocks = std::atoi(argv[5]);
  const double test_s = argc > 6 ? std::atof(argv[6]) : 10.0;
  if (argc > 7) lp.partner_ridge = std::atof(argv[7]);
  if (argc > 8) kA = std::atof(argv[8]) * testing::kDegToRad;
  if (argc > 9) kW = 2.0 * testing::kPi * std::atof(argv[9]);
  lp.omega_radps = kW;
  // The kind's AHE tuning (smac_fdi_kind.cpp: elevators lambda 8).
  sf::ControllerTuning tuning;
  tuning.elevator.lambda_steps = 8;
  const sf::SmacFdi::Params fp = sf::smac_fdi_params(testing::smac_aircraft(), tuning);
  std::printf(
      "%s, %d seed(s); A %.1f deg, %.2f Hz; lock-in z %.2f, blocks %d..%d, test %.1f s, "
      "ridge %.2f\n",
      wind ? "Dryden W20 18.1 m/s" : "calm air", seeds, kA / testing::kDegToRad,
      kW / (2.0 * testing::kPi), lp.z, lp.min_blocks, lp.max_blocks, test_s, lp.partner_ridge);
  std::printf(
      "%-9s %-13s | Lambda mean  >thr  (thr) | |Z(y)|/A   sd  | react  sd  |c|/A | "
      "phi^ mean  sd   min   max | healthy failed undecided | t_verdict mean max\n",
      "surface", "case");
  for (int s = 0; s < 5; ++s) {
    for (Case c : {Case::healthy, Case::stuck, Case::partner_stuck}) {
      if (c == Case::partner_stuck && kPartner[s] < 0) continue;
      Stats lam, above, gyro, react, cmag, phi, tv;
      int verdicts[3] = {0, 0, 0};
      const double thr = fp.isolator.surfaces[static_cast<std::size_t>(s)].lambda_threshold_rad;
      for (int seed = 1; seed <= seeds; ++seed) {
        const std::vector<Sample> rec = fly(s, c, static_cast<std::uint64_t>(seed), wind);
        sf::ActuatorHealthEvaluator ahe(fp.health);
        for (const Sample& x : rec) {
          // Eq. (17) channels only: no coherent references.
          const double L =
              ahe.step({x.command, x.excitation, model::SurfaceVector(), model::SurfaceVector()})
                  .lambda_rad[s];
          if (x.t_s >= 21.0) {
            lam.add(L);
            above.add(L > thr ? 1.0 : 0.0);
          }
        }
        // 1 s blocks from 20.5 s.
        for (double t0 = 20.5; t0 + 1.0 <= 60.0; t0 += 1.0) {
          std::vector<double> t, y, ci, ds;
          for (const Sample& x : rec) {
            if (x.t_s < t0 || x.t_s >= t0 + 1.0 - 1e-9) continue;
            t.push_back(x.t_s);
            y.push_back(x.gyro_axis);
            ci.push_back(x.command[s]);
            ds.push_back(x.excitation[s]);
          }
          const std::complex<double> zs = lockin(ds, t);
          gyro.add(std::abs(lockin(y, t)) / kA);
          react.add(-std::real(lockin(ci, t) / zs));
          cmag.add(std::abs(lockin(ci, t) / zs));
        }
        // Fresh sequential tests every 4 s.
        for (double t0 = 20.0; t0 + test_s <= 60.0; t0 += 4.0) {
          sf::LockInHealthEvaluator ev(lp);
          sf::LockInHealthEvaluator::Output o;
          double t_end = t0 + test_s;
          for (const Sample& x : rec) {
            if (x.t_s < t0 || x.t_s >= t0 + test_s) continue;
            o = ev.step(x.lock_in);
            if (o.verdict != sf::LockInHealthEvaluator::Verdict::undecided) {
              t_end = x.t_s;
              break;
            }
          }
          phi.add(o.missing_fraction);
          ++verdicts[static_cast<int>(o.verdict)];
          if (o.verdict != sf::LockInHealthEvaluator::Verdict::undecided) tv.add(t_end - t0);
        }
      }
      const char* cn =
          c == Case::healthy ? "healthy" : (c == Case::stuck ? "STUCK" : "partner stuck");
      std::printf(
          "%-9s %-13s | %.4f  %5.1f%% (%.4f) | %5.2f  %5.2f | %5.2f %5.2f %5.2f | "
          "%5.2f %5.2f %5.2f %5.2f | %3d %3d %3d | %5.2f %5.2f\n",
          kNames[s], cn, lam.mean(), 100.0 * above.mean(), thr, gyro.mean(), gyro.sd(),
          react.mean(), react.sd(), cmag.mean(), phi.mean(), phi.sd(), phi.min(), phi.max(),
          verdicts[1], verdicts[2], verdicts[0], tv.mean(), tv.max());
    }
  }
  return 0;
}
