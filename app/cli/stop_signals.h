// SPDX-License-Identifier: MIT
#pragma once

#include <csignal>

namespace fdisim::cli {

/// SIGINT, SIGTERM and SIGHUP noted instead of killing the process, while it lives (one at a
/// time): a long command polls requested() and ends cleanly, keeping what it wrote. The
/// previous handlers come back when it goes.
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  bool requested() const;
  /// The signal that asked, 0 if none.
  int signal() const;

 private:
  using Action = struct sigaction;
  Action old_int_{};
  Action old_term_{};
  Action old_hup_{};
};

}  // namespace fdisim::cli
