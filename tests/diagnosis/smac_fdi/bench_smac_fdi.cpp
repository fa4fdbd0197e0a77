// SPDX-License-Identifier: MIT
// Cost of one SmacFdi::step (the paper's point, Sec. 5.1: it fits a microcontroller).
// Inputs are recorded from the closed loop of the Sec. 4 scenario (so the isolator and the
// excitation run too), then the diagnoser is timed alone on them; prints the median over
// batches of the per-step cost in ns; the same with the lock-in health evaluation on
// (health: lock_in; its cost falls on the steps with a surface under test), and with the
// robust preset's switches.
//   build/tests/diagnosis/smac_fdi/bench_smac_fdi
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "smac_loop.h"

int main() {
  using namespace fdisim;
  testing::SmacLoopSetup setup;
  setup.faults = testing::paper_faults();
  testing::SmacLoop loop(setup);
  std::vector<diagnosis::smac_fdi::SmacFdi::Input> inputs;
  for (std::int64_t k = 0; k < 300 * 200; ++k) {
    loop.step();
    if (!loop.fdi_stepped()) continue;
    diagnosis::smac_fdi::SmacFdi::Input in;
    in.gyro_B_radps = loop.readings().gyro_B_radps;
    in.air = {loop.readings().airspeed_mps, loop.readings().alpha_rad, loop.readings().beta_rad};
    in.command_rad = loop.fdi_command();
    in.accel_B_mps2 = loop.readings().accel_B_mps2;
    in.euler_rad = loop.readings().euler_rad;
    inputs.push_back(in);
  }
  // The paper's AHE; every channel's coherent detector (smac-fdi-paper uses it for the
  // rudder: this is its upper bound); the lock-in health evaluation; the robust preset's
  // switches (the normalised detector and the response test on the attitude).
  const char* variants[] = {"", " (ahe_detector: coherent)", " (health: lock_in)",
                            " (robust: normalized, response_test, attitude)"};
  for (int v = 0; v < 4; ++v) {
    auto params = loop.fdi().params();
    params.use_lock_in = v == 2;
    if (v == 3) {
      params.use_response = true;
      params.response_attitude = true;
      params.detector.normalized = true;
    }
    if (v == 1) {
      for (auto& c : params.health.channels) {
        c.detector = diagnosis::smac_fdi::ActuatorHealthEvaluator::Detector::coherent;
      }
    }
    const std::size_t batch = 1000;
    std::vector<double> ns_per_step;
    double sink = 0.0;
    for (int repeat = 0; repeat < 5; ++repeat) {
      diagnosis::smac_fdi::SmacFdi fdi(params);
      for (std::size_t start = 0; start + batch <= inputs.size(); start += batch) {
        const auto t0 = std::chrono::steady_clock::now();
        for (std::size_t j = start; j < start + batch; ++j) {
          sink += fdi.step(inputs[j]).gamma2_radps;
        }
        const auto t1 = std::chrono::steady_clock::now();
        ns_per_step.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() / batch);
      }
    }
    std::sort(ns_per_step.begin(), ns_per_step.end());
    std::printf(
        "SmacFdi::step%s: median %.1f ns per step (%zu batches of %zu steps; min %.1f, "
        "max %.1f) [sink %g]\n",
        variants[v], ns_per_step[ns_per_step.size() / 2], ns_per_step.size(), batch,
        ns_per_step.front(), ns_per_step.back(), sink);
  }
  return 0;
}
