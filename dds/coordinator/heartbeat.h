// SPDX-License-Identifier: MIT
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

// The launch watches its coordinator (issue 24: SIGSTOP of the coordinator hung the launch for
// ever, SIGKILL lost the run directory). The coordinator writes a line on an inherited pipe
// from the loops that drive the run, "<last complete step>\n", or "finishing <step>\n" once it
// writes the run's files; the launch reads them. Beats come from the loops themselves, not from
// a thread of their own, so a coordinator that no longer turns its loop falls silent too.
namespace fdisim::coordinator {

/// Coordinator side: beat() at most every `period`, never blocking (a full pipe drops a beat).
class HeartbeatWriter {
 public:
  explicit HeartbeatWriter(int fd = -1,
                           std::chrono::milliseconds period = std::chrono::milliseconds(100))
      : fd_(fd), period_(period) {}
  void beat(std::int64_t complete_step, bool finishing = false);

 private:
  int fd_;
  std::chrono::milliseconds period_;
  std::chrono::steady_clock::time_point last_{};
};

/// Launch side: the text read from the pipe, line by line.
class HeartbeatReader {
 public:
  /// Takes what was read; returns true when it completed at least one beat.
  bool take(const char* data, std::size_t n, std::chrono::steady_clock::time_point now);
  std::optional<std::chrono::steady_clock::time_point> last_beat() const { return last_beat_; }
  std::int64_t complete_step() const { return step_; }
  bool finishing() const { return finishing_; }

 private:
  std::string partial_;
  std::optional<std::chrono::steady_clock::time_point> last_beat_;
  std::int64_t step_ = -1;
  bool finishing_ = false;
};

}  // namespace fdisim::coordinator
