// SPDX-License-Identifier: MIT
#include "process_fixture.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "dds/launch/domain_claim.h"
#include "dds/launch/shm_cleanup.h"

namespace fdisim::testing {

Process::Process(const std::vector<std::string>& args, const std::string& log_path)
    : log_path_(log_path) {
  pid_ = ::fork();
  if (pid_ == 0) {
    ::setpgid(0, 0);
    const int fd = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  ::setpgid(pid_, pid_);
}

Process::~Process() {
  // A test that failed half-way: let the launch stop its children and clean up first.
  if (!reaped_ && wait(0) == -1) {
    ::kill(pid_, SIGINT);
    ::kill(pid_, SIGINT);  // the second Ctrl-C: the launch SIGKILLs its children at once
    wait(5);
  }
  ::kill(-pid_, SIGCONT);
  ::kill(-pid_, SIGKILL);
  if (!reaped_) ::waitpid(pid_, nullptr, 0);
}

int Process::wait(double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!reaped_) {
    int status = 0;
    const pid_t r = ::waitpid(pid_, &status, WNOHANG);
    if (r == pid_) {
      reaped_ = true;
      return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    }
    if (std::chrono::steady_clock::now() > deadline) return -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));  // test polling, not timing
  }
  return -2;
}

std::string Process::log() const {
  std::ifstream in(log_path_);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool wait_for_log(Process& p, const std::string& text, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < deadline) {
    if (p.log().find(text) != std::string::npos) return true;
    if (::waitpid(p.pid(), nullptr, WNOHANG | WNOWAIT) == p.pid()) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

namespace {

std::vector<std::string> cmdline(const std::filesystem::path& proc) {
  std::ifstream in(proc / "cmdline", std::ios::binary);
  std::vector<std::string> args;
  std::string arg;
  while (std::getline(in, arg, '\0')) args.push_back(arg);
  return args;
}

}  // namespace

std::vector<pid_t> processes_with_arg(const std::string& needle, const std::string& value) {
  std::vector<pid_t> pids;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator("/proc", ec)) {
    const std::string name = e.path().filename().string();
    if (name.empty() || !std::isdigit(static_cast<unsigned char>(name[0]))) continue;
    const auto args = cmdline(e.path());
    for (std::size_t i = 0; i + 1 < args.size(); ++i) {
      if (args[i] == needle && args[i + 1] == value) {
        pids.push_back(static_cast<pid_t>(std::stol(name)));
        break;
      }
    }
  }
  return pids;
}

pid_t member_pid(const std::string& member, int domain) {
  for (pid_t pid : processes_with_arg("--domain", std::to_string(domain))) {
    const auto args = cmdline("/proc/" + std::to_string(pid));
    for (std::size_t i = 0; i + 1 < args.size(); ++i) {
      if (args[i] == "component" && args[i + 1] == member) return pid;
    }
  }
  return -1;
}

pid_t coordinator_pid(int domain) {
  for (pid_t pid : processes_with_arg("--domain", std::to_string(domain))) {
    const auto args = cmdline("/proc/" + std::to_string(pid));
    if (args.size() > 1 && args[1] == "coordinator") return pid;
  }
  return -1;
}

namespace {

std::set<std::string> unused_new_shm(const std::set<std::string>& before) {
  const std::set<std::string> used = launch::shm_files_in_use();
  std::set<std::string> stale;
  for (const auto& f : launch::fastdds_shm_files()) {
    if (!before.count(f) && !used.count(f)) stale.insert(f);
  }
  return stale;
}

}  // namespace

int claim_test_domain() {
  // Claims live as long as the test process; a failed claim is a broken machine, not a pass.
  static std::vector<launch::DomainClaim> claims;
  launch::DomainClaim c =
      launch::DomainClaim::claim(100, 199, 100 + static_cast<int>(::getpid() % 100));
  if (!c.held())
    throw std::runtime_error("no free DDS domain in 100..199 (" + launch::DomainClaim::lock_dir() +
                             ")");
  claims.push_back(std::move(c));
  return claims.back().domain();
}

std::set<std::string> stale_shm(const std::set<std::string>& before) {
  // /dev/shm is shared with every other Fast DDS user of the machine: another run's SIGKILLed
  // child (the crash tests of every worktree) leaves unmapped files for a second or two until
  // its own launch removes them, which this check would blame on our run. Our run has ended
  // and nobody removes its leftovers any more, so a file of ours stays: keep only what is
  // still stale after up to 3 s.
  std::set<std::string> stale = unused_new_shm(before);
  for (int i = 0; i < 6 && !stale.empty(); ++i) {
    ::usleep(500'000);
    std::set<std::string> still;
    for (const auto& f : unused_new_shm(before)) {
      if (stale.count(f)) still.insert(f);
    }
    stale = std::move(still);
  }
  return stale;
}

std::string launch_credentials(const Process& launch, const std::string& out,
                               const std::string& identity) {
  return out + ".partial-" + std::to_string(launch.pid()) + "/credentials/" + identity;
}

std::string fdisim_exe() { return std::string(FDISIM_BINARY_DIR) + "/bin/fdisim"; }
std::string source_path(const std::string& relative) {
  return std::string(FDISIM_SOURCE_DIR) + "/" + relative;
}
std::string scratch_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("fdisim-dds-test-" + std::to_string(::getpid())) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

}  // namespace fdisim::testing
