// SPDX-License-Identifier: MIT
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

namespace fdisim::cli {

/// Progress on stderr for runs longer than a second: a live line on a terminal, a line per
/// 10% otherwise (CI logs). Silent for short runs and when quiet.
class Progress {
 public:
  Progress(std::string label, bool quiet);
  void update(std::int64_t done, std::int64_t total);

 private:
  std::string label_;
  bool quiet_;
  bool tty_;
  bool shown_ = false;
  int last_decile_ = -1;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace fdisim::cli
