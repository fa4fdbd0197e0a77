// SPDX-License-Identifier: MIT
#include "components/dds/control.h"

#include <atomic>
#include <csignal>
#include <fstream>
#include <signal.h>
#include <sstream>
#include <unistd.h>

namespace fdisim::dds {
namespace {

std::atomic<int> g_stop_signal{0};

extern "C" void on_stop_signal(int sig) { g_stop_signal.store(sig); }

}  // namespace

std::string host_name() {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0) return "unknown";
  return name;
}

ProcessState process_state(long long pid) {
  ProcessState st;
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return st;
  // pid (comm) S ...: the state follows the last ')'.
  const auto close = line.rfind(')');
  if (close == std::string::npos || close + 2 >= line.size()) return st;
  const char state = line[close + 2];
  st.alive = state != 'Z' && state != 'X';
  st.stopped = state == 'T' || state == 't';
  return st;
}

bool stop_requested() { return g_stop_signal.load() != 0; }
int stop_signal() { return g_stop_signal.load(); }

void install_stop_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  sigaction(SIGHUP, &sa, nullptr);
  std::signal(SIGPIPE, SIG_IGN);
}

}  // namespace fdisim::dds
