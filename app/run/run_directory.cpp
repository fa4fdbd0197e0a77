// SPDX-License-Identifier: MIT
#include "app/run/run_directory.h"

#include <ctime>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include <unistd.h>

namespace fdisim::run {

namespace fs = std::filesystem;

RunDirectory::RunDirectory(std::string final_path, bool replace)
    : final_(std::move(final_path)), replace_(replace) {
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
