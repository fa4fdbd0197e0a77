// SPDX-License-Identifier: MIT
#include "app/cli/progress.h"

#include <cstdio>

#include <unistd.h>

namespace fdisim::cli {

Progress::Progress(std::string label, bool quiet)
    : label_(std::move(label)),
      quiet_(quiet),
      tty_(::isatty(2) != 0),
      start_(std::chrono::steady_clock::now()) {}

void Progress::update(std::int64_t done, std::int64_t total) {
  if (quiet_ || total <= 0) return;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (!shown_ && elapsed < 1.0) return;
  shown_ = true;
  const double fraction = static_cast<double>(done) / static_cast<double>(total);
  const double eta = fraction > 0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
  const bool finished = done >= total;
  if (tty_) {
    std::fprintf(stderr, "\r%s: %5.1f%%  elapsed %.1f s  left %.1f s   %s", label_.c_str(),
                 100.0 * fraction, elapsed, eta, finished ? "\n" : "");
  } else {
    const int decile = static_cast<int>(fraction * 10.0);
    if (decile == last_decile_) return;
    last_decile_ = decile;
    std::fprintf(stderr, "%s: %3d%%  elapsed %.1f s  left %.1f s\n", label_.c_str(), decile * 10,
                 elapsed, eta);
  }
  std::fflush(stderr);
}

}  // namespace fdisim::cli
