// SPDX-License-Identifier: MIT
#include "app/run/simulation.h"

#include <chrono>

#include "components/assembly.h"
#include "components/block_params.h"
#include "config/diagnosers/external_kind.h"
#include "components/diagnoser_component.h"
#include "config/diagnoser_changes.h"
#include "components/recorder_component.h"
#include "runtime/in_process_runner.h"

namespace fdisim {

RunResult run_in_process(const config::Scenario& s, const RunOptions& options) {
  config::refuse_external_diagnosers(s, "a run in one process (fdisim run, the harness)");
  RunResult result;
  result.dt_ns = s.dt_ns;
  result.run_id = setup::run_id_for(s);
  result.trim = setup::trim_for(s);

  runtime::InProcessRunner runner(result.run_id);
  const runtime::Membership membership = config::membership_of(s);
  runner.set_membership(&membership);
  const assembly::BuildContext context{result.trim, options.record_dir, &membership};
  components::RecorderComponent* recorder = nullptr;
  std::vector<const components::DiagnoserComponent*> diagnosers;
  for (const std::string& name : assembly::component_names(s, options.with_recorder)) {
    auto component = assembly::make_component(s, context, name);
    if (name == "recorder") recorder = static_cast<components::RecorderComponent*>(component.get());
    if (auto* d = dynamic_cast<components::DiagnoserComponent*>(component.get())) {
      diagnosers.push_back(d);
    }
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
  for (const components::DiagnoserComponent* d : diagnosers) {
    result.diagnoser_costs.push_back({d->name(), d->step_wall_ns(), d->steps_run()});
  }
  if (recorder) {
    result.has_metrics = true;
    result.metrics = recorder->metrics();
    for (std::size_t i = 0; i < s.diagnosers.size(); ++i) {
      result.diagnosers.push_back({s.diagnosers[i].name, s.diagnosers[i].kind, recorder->scores()[i],
                                   membership.intervals(s.diagnosers[i].name)});
    }
  }
  result.diagnoser_changes = membership.changes();
  return result;
}

}  // namespace fdisim
