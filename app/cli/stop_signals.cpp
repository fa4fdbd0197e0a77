// SPDX-License-Identifier: MIT
#include "app/cli/stop_signals.h"

namespace fdisim::cli {
namespace {

volatile std::sig_atomic_t g_signal = 0;

extern "C" void note_signal(int signal) { g_signal = signal; }

}  // namespace

StopSignals::StopSignals() {
  g_signal = 0;
  struct sigaction a {};
  a.sa_handler = note_signal;
  sigemptyset(&a.sa_mask);
  ::sigaction(SIGINT, &a, &old_int_);
  ::sigaction(SIGTERM, &a, &old_term_);
  ::sigaction(SIGHUP, &a, &old_hup_);
}

StopSignals::~StopSignals() {
  ::sigaction(SIGINT, &old_int_, nullptr);
  ::sigaction(SIGTERM, &old_term_, nullptr);
  ::sigaction(SIGHUP, &old_hup_, nullptr);
}

bool StopSignals::requested() const { return g_signal != 0; }

int StopSignals::signal() const { return g_signal; }

}  // namespace fdisim::cli
