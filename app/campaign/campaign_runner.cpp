// SPDX-License-Identifier: MIT
#include "app/campaign/campaign_runner.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <limits>
#include <mutex>
#include <optional>
#include <thread>

#include "runtime/run_fingerprint.h"

namespace fdisim::campaign {
namespace {

constexpr std::int64_t kNever = std::numeric_limits<std::int64_t>::max();

struct Interrupted {};

double seconds(std::int64_t ns) { return static_cast<double>(ns) * 1e-9; }

std::int64_t step_period_ns(const config::Scenario& s, const std::string& diagnoser) {
  for (const config::DiagnoserSpec& d : s.diagnosers) {
    if (d.name == diagnoser) return d.rate_divider * s.dt_ns;
  }
  return s.dt_ns;
}

struct Outcome {
  int index = 0;
  std::optional<RunRows> rows;  // empty: interrupted, not recorded
};

Outcome execute(const Campaign& campaign, int index, const std::atomic<bool>* stop) {
  Outcome outcome;
  outcome.index = index;
  RunRows failed;
  failed.run.index = index;
  failed.run.status = "failed";
  const auto t0 = std::chrono::steady_clock::now();
  try {
    const DrawnRun drawn = draw_run(campaign, index);
    failed.run.seed = drawn.scenario.seed;
    failed.run.fault_class = drawn.fault_class;
    failed.run.scenario_yaml = drawn.scenario_yaml;
    RunOptions options;  // no files: the recorder scores only
    if (stop) {
      options.progress = [stop](std::int64_t, std::int64_t) {
        if (stop->load()) throw Interrupted{};
      };
    }
    const RunResult result = run_in_process(drawn.scenario, options);
    std::optional<RunResult> twin;
    if (campaign.autopilot_twin && drawn.scenario.mrac.enabled) {
      config::Scenario plain = drawn.scenario;
      plain.mrac.enabled = false;  // the autopilot flies the elevators
      twin = run_in_process(plain, options);
    }
    outcome.rows = rows_of(drawn, result, twin ? &*twin : nullptr);
    return outcome;
  } catch (const Interrupted&) {
    return outcome;
  } catch (const std::exception& e) {
    failed.run.error = e.what();
  } catch (...) {
    failed.run.error = "unknown exception";
  }
  failed.run.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  outcome.rows = std::move(failed);
  return outcome;
}

}  // namespace

std::optional<TrackingRow> tracking_row(int run, const std::string& controller,
                                        const RunResult& result) {
  if (!result.tracking) return std::nullopt;
  const record::PitchTracking& t = *result.tracking;
  TrackingRow row;
  row.run = run;
  row.controller = controller;
  row.from_s = t.from_s();
  row.rms_rad = t.rms_rad();
  row.peak_rad = t.peak_rad();
  row.settled_rad = t.settled_rad();
  row.lost = t.lost();
  if (t.lost_ns()) row.lost_s = seconds(*t.lost_ns());
  return row;
}

RunRows rows_of(const DrawnRun& drawn, const RunResult& result, const RunResult* twin) {
  RunRows rows;
  rows.run.index = drawn.index;
  rows.run.seed = drawn.scenario.seed;
  rows.run.fault_class = drawn.fault_class;
  rows.run.status = "ok";
  rows.run.wall_time_s = result.wall_time_s;
  rows.run.scenario_yaml = drawn.scenario_yaml;
  rows.run.fingerprint = runtime::to_hex(result.fingerprint);
  for (const RunResult::DiagnoserScores& d : result.diagnosers) {
    const record::FdiScorer& scorer = d.scorer;
    const std::vector<std::string>& targets = scorer.targets();
    const std::int64_t period_ns = step_period_ns(drawn.scenario, d.name);
    for (std::size_t f = 0; f < scorer.faults().size(); ++f) {
      const record::ScoredFault& fault = scorer.faults()[f];
      const record::FaultScore& score = scorer.scores()[f];
      ResultRow r;
      r.run = drawn.index;
      r.fault = fault.index;
      r.diagnoser = d.name;
      r.kind = d.kind;
      const std::size_t i = static_cast<std::size_t>(fault.index);
      r.fault_class = i < drawn.fault_classes.size() ? drawn.fault_classes[i] : drawn.fault_class;
      r.fault_kind = fault.kind;
      r.target = fault.target;
      r.magnitude = i < drawn.magnitudes.size() ? drawn.magnitudes[i] : drawn.magnitude;
      r.start_s = seconds(fault.start_ns);
      if (fault.end_ns != kNever) r.end_s = seconds(fault.end_ns);
      r.can_isolate = std::find(targets.begin(), targets.end(), fault.target) != targets.end();
      r.detected = score.detection_delay_ns.has_value();
      if (score.detection_delay_ns) r.detection_delay_s = seconds(*score.detection_delay_ns);
      r.alarm_at_start = score.detection_delay_ns && *score.detection_delay_ns < period_ns;
      if (score.isolation_delay_ns) r.isolation_delay_s = seconds(*score.isolation_delay_ns);
      r.isolated_as = score.isolated_as;
      r.isolation_correct = !score.isolated_as.empty() && score.isolated_as == fault.target;
      if (score.removal_delay_ns) r.removal_delay_s = seconds(*score.removal_delay_ns);
      if (score.correct_isolation_delay_ns)
        r.correct_isolation_delay_s = seconds(*score.correct_isolation_delay_ns);
      r.correct_isolation_share = score.correct_isolation_share();
      r.longest_ambiguity_s = seconds(score.longest_ambiguity_ns);
      rows.results.push_back(std::move(r));
    }
    // Fault-free time: the diagnoser's steps at which a false alarm could be raised (no fault
    // active, none awaiting removal), each standing for one diagnoser period.
    FalseAlarmRow fa;
    fa.run = drawn.index;
    fa.diagnoser = d.name;
    fa.count = static_cast<int>(scorer.false_alarm_times_ns().size());
    fa.fault_free_s = seconds(scorer.quiet_steps() * period_ns);
    fa.alarm_s = seconds(scorer.quiet_alarm_steps() * period_ns);
    rows.false_alarms.push_back(fa);
  }
  for (const RunResult::DiagnoserCost& c : result.diagnoser_costs) {
    std::string kind;
    for (const config::DiagnoserSpec& spec : drawn.scenario.diagnosers) {
      if (spec.name == c.name) kind = spec.kind;
    }
    rows.costs.push_back({c.name, kind, c.step_wall_ns, c.steps});
  }
  // Tracking rows for the runs of an MRAC campaign only (the loops of the others are not
  // under test): the MRAC's own, and its plain-autopilot twin's.
  if (drawn.scenario.mrac.enabled) {
    if (auto row = tracking_row(drawn.index, "mrac", result)) rows.tracking.push_back(*row);
    if (twin) {
      if (auto row = tracking_row(drawn.index, "autopilot", *twin)) rows.tracking.push_back(*row);
    }
  }
  return rows;
}

RunnerSummary run_campaign(const Campaign& campaign, Database& db, const RunnerOptions& options) {
  if (options.shard_count < 1 || options.shard_index < 0 ||
      options.shard_index >= options.shard_count) {
    throw std::invalid_argument("shard: expected i/n with 0 <= i < n");
  }
  db.bind_campaign({campaign.name, campaign.file_hash, campaign.base_path, campaign.runs,
                    campaign.seed, campaign.path, campaign.file_text});
  RunnerSummary summary;
  const std::set<int> recorded = db.recorded_runs();
  std::vector<int> todo;
  const int runs = options.first > 0 ? std::min(options.first, campaign.runs) : campaign.runs;
  for (int i = options.shard_index; i < runs; i += options.shard_count) {
    ++summary.in_shard;
    if (recorded.count(i))
      ++summary.skipped;
    else
      todo.push_back(i);
  }
  int jobs =
      options.jobs > 0 ? options.jobs : static_cast<int>(std::thread::hardware_concurrency());
  jobs = std::max(1, std::min(jobs, static_cast<int>(todo.size())));

  std::mutex mutex;
  std::condition_variable ready;
  std::deque<Outcome> finished;
  std::atomic<std::size_t> next{0};
  std::atomic<bool> abort{false};  // the writer failed: stop the workers
  int running = jobs;
  std::vector<std::thread> workers;
  const auto stopped = [&] { return abort.load() || (options.stop && options.stop->load()); };
  for (int w = 0; w < jobs && !todo.empty(); ++w) {
    workers.emplace_back([&] {
      for (;;) {
        if (stopped()) break;
        const std::size_t n = next.fetch_add(1);
        if (n >= todo.size()) break;
        Outcome o = execute(campaign, todo[n], options.stop);
        const std::lock_guard<std::mutex> lock(mutex);
        finished.push_back(std::move(o));
        ready.notify_one();
      }
      const std::lock_guard<std::mutex> lock(mutex);
      --running;
      ready.notify_one();
    });
  }
  if (todo.empty()) running = 0;

  std::exception_ptr error;
  for (;;) {
    std::unique_lock<std::mutex> lock(mutex);
    ready.wait(lock, [&] { return !finished.empty() || running == 0; });
    if (finished.empty()) break;
    Outcome o = std::move(finished.front());
    finished.pop_front();
    lock.unlock();
    if (!o.rows) {
      summary.interrupted = true;
      continue;
    }
    if (error) continue;
    try {
      db.write_run(o.rows->run, o.rows->results, o.rows->false_alarms, o.rows->costs,
                   o.rows->tracking);
    } catch (...) {
      error = std::current_exception();
      abort = true;
      continue;
    }
    ++summary.ran;
    if (o.rows->run.status != "ok") ++summary.failed;
    if (options.progress) options.progress(summary.ran, static_cast<int>(todo.size()));
  }
  for (std::thread& t : workers) t.join();
  if (error) std::rethrow_exception(error);
  if (options.stop && options.stop->load() && summary.skipped + summary.ran < summary.in_shard) {
    summary.interrupted = true;
  }
  return summary;
}

}  // namespace fdisim::campaign
