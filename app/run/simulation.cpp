// SPDX-License-Identifier: MIT
#include "app/run/simulation.h"

#include <chrono>

#include "app/run/scores.h"
#include "components/assembly.h"
#include "components/block_params.h"
#include "components/diagnoser_component.h"
#include "config/diagnoser_changes.h"
#include "config/diagnosers/external_kind.h"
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
  // Built once here for the scoring, the recorder and a reconfiguring autopilot.
  const std::vector<assembly::DiagnoserNames> names =
      s.diagnosers.empty() ? std::vector<assembly::DiagnoserNames>{}
                           : assembly::diagnoser_names(s, result.trim);
  record::RunScoring scoring = run::make_scoring(s, names, membership, &result.trim);
  assembly::BuildContext context{result.trim, options.record_dir, &membership, &scoring, &names};
  std::vector<const components::DiagnoserComponent*> diagnosers;
  for (const std::string& name : assembly::component_names(s)) {
    if (!options.with_sinks && !assembly::declaration(s, name).publishes()) continue;
    auto component = assembly::make_component(s, context, name);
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
    try {
      runner.step(k);
    } catch (const runtime::StepFailure& e) {
      runner.finish();  // the files hold every step before k
      throw RunEndedEarly(e.what(), e.component(), k - 1);
    }
    if (k % kProgressEvery == 0) {
      if (options.progress) options.progress(k, last + 1);
      if (options.stop_requested && options.stop_requested() && k < last) {
        runner.finish();
        throw RunEndedEarly("interrupted after step " + std::to_string(k), "", k);
      }
    }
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
  run::add_scores(s, scoring, membership, result);
  result.diagnoser_changes = membership.changes();
  return result;
}

}  // namespace fdisim
