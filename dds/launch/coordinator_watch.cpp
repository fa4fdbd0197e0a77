// SPDX-License-Identifier: MIT
#include "dds/launch/coordinator_watch.h"

#include <unistd.h>
#include <cerrno>
#include <cstdio>

#include "app/run/run_files.h"

namespace fdisim::launch {

CoordinatorWatch::CoordinatorWatch(int fd, double stall_timeout_s, double join_timeout_s)
    : fd_(fd),
      stall_timeout_s_(stall_timeout_s),
      started_(Clock::now()),
      startup_s_(join_timeout_s + stall_timeout_s) {}

CoordinatorWatch::~CoordinatorWatch() {
  if (fd_ >= 0) ::close(fd_);
}

void CoordinatorWatch::read() {
  if (fd_ < 0) return;
  char chunk[512];
  for (;;) {
    const ssize_t n = ::read(fd_, chunk, sizeof chunk);
    if (n > 0) {
      beats_.take(chunk, static_cast<std::size_t>(n), Clock::now());
      continue;
    }
    if (n == 0 || (errno != EAGAIN && errno != EINTR)) {
      ::close(fd_);  // the coordinator is gone; its exit status tells the rest
      fd_ = -1;
    }
    return;
  }
}

bool CoordinatorWatch::stalled(Clock::time_point now) {
  if (!reason_.empty() || fd_ < 0) return false;
  const auto last = beats_.last_beat();
  const double silent = std::chrono::duration<double>(now - last.value_or(started_)).count();
  const double limit = !last                ? startup_s_
                       : beats_.finishing() ? 10.0 * stall_timeout_s_
                                            : stall_timeout_s_;
  if (silent <= limit) return false;
  char text[200];
  std::snprintf(text, sizeof text,
                "the coordinator stalled: no heartbeat for %.1f s (stopped or hung)%s; last "
                "complete step %lld",
                silent, beats_.finishing() ? " while writing the run's files" : "",
                static_cast<long long>(beats_.complete_step()));
  reason_ = text;
  return true;
}

void CoordinatorWatch::died(const std::string& how) {
  if (!reason_.empty()) return;
  reason_ = how + "; last complete step " + std::to_string(beats_.complete_step());
}

void write_failed_summary(const std::string& dir, const config::Scenario& scenario,
                          const std::string& error, std::int64_t last_complete_step) {
  run::write_resolved_scenario(dir, scenario);
  run::write_ended_early_summary(dir, scenario,
                                 {"launch", "failed", error, "coordinator", last_complete_step});
}

}  // namespace fdisim::launch
