// SPDX-License-Identifier: MIT
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

#include "config/scenario.h"
#include "dds/coordinator/heartbeat.h"

// The launch's watch of its coordinator (issue 24): its heartbeat pipe read in the launch's
// poll loop; silence beyond the stall timeout (SIGSTOP, a hang) or its death by a signal end
// the run as the coordinator's failure, and the run directory is kept with what it holds.
namespace fdisim::launch {

class CoordinatorWatch {
 public:
  using Clock = std::chrono::steady_clock;
  /// `fd`: the pipe's read end (non-blocking; owned). Before the first beat the coordinator
  /// has `join_timeout_s` + `stall_timeout_s` (start-up and admission); then `stall_timeout_s`
  /// between beats, and ten times that once it writes the run's files (scoring a long run).
  CoordinatorWatch(int fd, double stall_timeout_s, double join_timeout_s);
  ~CoordinatorWatch();
  CoordinatorWatch(const CoordinatorWatch&) = delete;
  CoordinatorWatch& operator=(const CoordinatorWatch&) = delete;

  int fd() const { return fd_; }
  /// Reads whatever the pipe holds.
  void read();
  /// True once, at the first call that finds the coordinator silent too long; reason() says so.
  bool stalled(Clock::time_point now);
  /// The coordinator ended without an exit code (`how`), unless a stall was already found.
  void died(const std::string& how);

  /// Empty while the coordinator is well.
  const std::string& reason() const { return reason_; }
  /// The last step every member completed, as the last beat said (-1: none yet).
  std::int64_t complete_step() const { return beats_.complete_step(); }

 private:
  int fd_;
  double stall_timeout_s_;
  Clock::time_point started_;
  double startup_s_;
  coordinator::HeartbeatReader beats_;
  std::string reason_;
};

/// summary.json of a run whose coordinator died or stalled: verdict failed, the error, the
/// coordinator as the failed component, the last complete step; and the resolved scenario.
void write_failed_summary(const std::string& dir, const config::Scenario& scenario,
                          const std::string& error, std::int64_t last_complete_step);

}  // namespace fdisim::launch
