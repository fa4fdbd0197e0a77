// SPDX-License-Identifier: MIT
#include "dds/control.h"

#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>
#include <atomic>
#include <csignal>
#include <fstream>
#include <sstream>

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

std::string host_id() {
  std::ifstream boot("/proc/sys/kernel/random/boot_id");
  std::string boot_id;
  struct stat ns {};
  if (!std::getline(boot, boot_id) || boot_id.empty() || ::stat("/proc/self/ns/pid", &ns) != 0) {
    return "";
  }
  return boot_id + "/" + std::to_string(static_cast<unsigned long long>(ns.st_ino));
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

std::vector<runtime::MembershipChange> from_msg(const std::vector<ctl::MembershipChange>& changes) {
  std::vector<runtime::MembershipChange> out;
  for (const ctl::MembershipChange& c : changes) {
    runtime::MembershipChange m;
    m.step = c.step();
    m.name = c.diagnoser().to_string();
    m.action = c.action() == ctl::CHANGE_ADD      ? runtime::MembershipChange::Action::add
               : c.action() == ctl::CHANGE_REMOVE ? runtime::MembershipChange::Action::remove
                                                  : runtime::MembershipChange::Action::activate;
    out.push_back(m);
  }
  return out;
}

ctl::MembershipChange to_msg(const runtime::MembershipChange& c) {
  ctl::MembershipChange m;
  m.step(c.step);
  m.diagnoser(c.name);
  switch (c.action) {
    case runtime::MembershipChange::Action::add:
      m.action(ctl::CHANGE_ADD);
      break;
    case runtime::MembershipChange::Action::remove:
      m.action(ctl::CHANGE_REMOVE);
      break;
    case runtime::MembershipChange::Action::activate:
      m.action(ctl::CHANGE_ACTIVATE);
      break;
  }
  return m;
}

}  // namespace fdisim::dds
