// SPDX-License-Identifier: MIT
#include "dds/coordinator/heartbeat.h"

#include <unistd.h>
#include <cstdio>
#include <cstdlib>

namespace fdisim::coordinator {

void HeartbeatWriter::beat(std::int64_t complete_step, bool finishing) {
  if (fd_ < 0) return;
  const auto now = std::chrono::steady_clock::now();
  if (!finishing && now - last_ < period_) return;
  last_ = now;
  char line[48];
  const int n = std::snprintf(line, sizeof line, "%s%lld\n", finishing ? "finishing " : "",
                              static_cast<long long>(complete_step));
  // The launch's end is non-blocking too; a beat lost to a full pipe is followed by the next.
  const ssize_t written = ::write(fd_, line, static_cast<std::size_t>(n));
  (void)written;
}

bool HeartbeatReader::take(const char* data, std::size_t n,
                           std::chrono::steady_clock::time_point now) {
  partial_.append(data, n);
  bool beat = false;
  for (std::size_t nl; (nl = partial_.find('\n')) != std::string::npos;) {
    std::string line = partial_.substr(0, nl);
    partial_.erase(0, nl + 1);
    const std::string prefix = "finishing ";
    if (line.compare(0, prefix.size(), prefix) == 0) {
      finishing_ = true;
      line.erase(0, prefix.size());
    }
    char* end = nullptr;
    const long long step = std::strtoll(line.c_str(), &end, 10);
    if (end == line.c_str() || *end != '\0') continue;  // not a beat: ignored
    step_ = step;
    last_beat_ = now;
    beat = true;
  }
  return beat;
}

}  // namespace fdisim::coordinator
