// SPDX-License-Identifier: MIT
#include "components/simulation.h"

#include <chrono>

#include "components/autopilot_component.h"
#include "components/block_params.h"
#include "components/plant_component.h"
#include "components/recorder_component.h"
#include "components/runtime/in_process_runner.h"
#include "components/sensors_component.h"

namespace fdisim {

RunResult run_in_process(const config::Scenario& s, const RunOptions& options) {
  RunResult result;
  result.dt_ns = s.dt_ns;
  result.run_id = setup::run_id_for(s);
  result.trim = setup::trim_for(s);

  runtime::InProcessRunner runner(result.run_id);
  runner.add(std::make_unique<components::PlantComponent>(setup::plant_params(s, result.trim)));
  if (s.sensors.enabled) {
    runner.add(std::make_unique<components::SensorsComponent>(setup::sensor_params(s),
                                                              s.sensors.rate_divider));
  }
  if (s.autopilot.enabled) {
    runner.add(std::make_unique<components::AutopilotComponent>(
        setup::autopilot_params(s, result.trim), s.autopilot.rate_divider));
  }
  components::RecorderComponent* recorder = nullptr;
  if (s.recorder.enabled && options.with_recorder) {
    components::RecorderComponent::Params p;
    p.out_dir = options.record_dir;
    p.dt_ns = s.dt_ns;
    for (const auto& surface : s.aircraft.surfaces) p.surface_names.push_back(surface.name);
    p.metrics.reference = s.autopilot.reference;
    auto component = std::make_unique<components::RecorderComponent>(p, s.recorder.rate_divider);
    recorder = component.get();
    runner.add(std::move(component));
  }
  runner.prepare();
  result.schedule = runner.schedule();

  const std::int64_t last = s.steps();
  const auto start = std::chrono::steady_clock::now();
  constexpr std::int64_t kProgressEvery = 2000;
  for (std::int64_t k = 0; k <= last; ++k) {
    runner.step(k);
    if (options.progress && k % kProgressEvery == 0) options.progress(k, last + 1);
  }
  runner.finish();
  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (options.progress) options.progress(last + 1, last + 1);

  result.steps = last;
  result.fingerprint = runner.fingerprint();
  if (recorder) {
    result.has_metrics = true;
    result.metrics = recorder->metrics();
  }
  return result;
}

}  // namespace fdisim
