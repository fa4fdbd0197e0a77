// SPDX-License-Identifier: MIT
#pragma once

#include <sys/types.h>
#include <set>
#include <string>
#include <vector>

namespace fdisim::testing {

/// A child process (e.g. `fdisim launch`) in its own process group, output to a log file.
/// The destructor kills the whole group (SIGCONT + SIGKILL) and reaps it, even when a test
/// fails half-way, so no test leaves processes behind.
class Process {
 public:
  Process(const std::vector<std::string>& args, const std::string& log_path);
  ~Process();
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;

  pid_t pid() const { return pid_; }
  /// Waits for the exit; returns the exit code (128 + signal when killed), or -1 on timeout.
  int wait(double timeout_s);
  /// The log so far.
  std::string log() const;

 private:
  pid_t pid_ = -1;
  bool reaped_ = false;
  std::string log_path_;
};

/// Waits until `text` appears in the process's log (false after the timeout or its exit).
bool wait_for_log(Process& p, const std::string& text, double timeout_s);

/// Live processes whose command line holds `needle` as one argument followed by `value`
/// (e.g. "--domain", "201"); the members of one launched run.
std::vector<pid_t> processes_with_arg(const std::string& needle, const std::string& value);
/// The pid of a launched run's member: `fdisim component NAME ... --domain D`.
pid_t member_pid(const std::string& name, int domain);
/// The pid of a launched run's coordinator: `fdisim coordinator ... --domain D`.
pid_t coordinator_pid(int domain);

/// Fast DDS files in /dev/shm that no live process maps or holds open and that were not in
/// `before`: stale leftovers.
std::set<std::string> stale_shm(const std::set<std::string>& before);

/// A DDS domain for this test process alone: claimed on this host (launch::DomainClaim) until
/// the process exits, so test suites run at the same time (other worktrees, a user's runs)
/// never share one. Each call claims another domain.
int claim_test_domain();

/// The credentials folder of `identity` that `fdisim launch` (process `launch`, writing run
/// directory `out`) made for its run: `<out>.partial-<launch pid>/credentials/<identity>`.
std::string launch_credentials(const Process& launch, const std::string& out,
                               const std::string& identity);

/// Path of the built fdisim executable and of a test scenario file.
std::string fdisim_exe();
std::string source_path(const std::string& relative);
/// A fresh folder for one test's output.
std::string scratch_dir(const std::string& name);

}  // namespace fdisim::testing
