// SPDX-License-Identifier: MIT
#include "app/run/run_directory.h"

#include <ctime>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include <signal.h>
#include <unistd.h>

#include <cerrno>

namespace fdisim::run {

namespace fs = std::filesystem;

namespace {

// The pid of a staging folder's name (<run>.partial-<pid>), or 0.
pid_t staging_pid(const std::string& name) {
  const std::string::size_type at = name.rfind(".partial-");
  if (at == std::string::npos || at + 9 >= name.size()) return 0;
  pid_t pid = 0;
  for (std::size_t i = at + 9; i < name.size(); ++i) {
    if (name[i] < '0' || name[i] > '9') return 0;
    pid = pid * 10 + (name[i] - '0');
  }
  return pid;
}

}  // namespace

void sweep_dead_staging(const std::string& folder) {
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(folder.empty() ? "." : folder, ec)) {
    const pid_t pid = staging_pid(e.path().filename().string());
    // A staging folder whose process is gone was killed before it could clean up (SIGKILL).
    if (pid > 0 && ::kill(pid, 0) == -1 && errno == ESRCH) {
      std::error_code ignored;
      fs::remove_all(e.path(), ignored);
    }
  }
}

RunDirectory::RunDirectory(std::string final_path, bool replace)
    : final_(std::move(final_path)), replace_(replace) {
  sweep_dead_staging(fs::path(final_).parent_path().string());
  if (fs::exists(final_) && !replace_) {
    throw std::runtime_error(final_ +
                             ": already exists (choose another --out, or --force to replace it)");
  }
  staging_ = final_ + ".partial-" + std::to_string(::getpid());
  std::error_code ec;
  fs::remove_all(staging_, ec);
  fs::create_directories(staging_, ec);
  if (ec) throw std::runtime_error(staging_ + ": cannot create directory: " + ec.message());
}

RunDirectory::~RunDirectory() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
  }
}

void RunDirectory::commit() {
  std::error_code ec;
  if (fs::exists(final_)) {
    fs::remove_all(final_, ec);
    if (ec) throw std::runtime_error(final_ + ": cannot replace: " + ec.message());
  }
  fs::rename(staging_, final_, ec);
  if (ec)
    throw std::runtime_error(final_ +
                             ": cannot move the run directory into place: " + ec.message());
  committed_ = true;
}

std::string default_run_path(const std::string& scenario_name) {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &utc);
  return "runs/" + scenario_name + "-" + stamp;
}

}  // namespace fdisim::run
