// SPDX-License-Identifier: MIT
#include "components/launch/shm_cleanup.h"

#include <cctype>
#include <filesystem>
#include <fstream>
#include <sys/stat.h>
#include <unistd.h>

namespace fdisim::launch {
namespace fs = std::filesystem;

namespace {

bool is_fastdds(const std::string& name) {
  return name.rfind("fastrtps_", 0) == 0 || name.rfind("sem.fastrtps_", 0) == 0 ||
         name.rfind("fast_datasharing_", 0) == 0;
}

}  // namespace

std::set<std::string> fastdds_shm_files() {
  std::set<std::string> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator("/dev/shm", ec)) {
    if (is_fastdds(e.path().filename().string())) files.insert(e.path().string());
  }
  return files;
}

std::set<std::string> shm_files_in_use() {
  std::set<std::string> used;
  std::error_code ec;
  for (const auto& proc : fs::directory_iterator("/proc", ec)) {
    const std::string pid = proc.path().filename().string();
    if (pid.empty() || !std::isdigit(static_cast<unsigned char>(pid[0]))) continue;
    std::ifstream maps(proc.path() / "maps");
    std::string line;
    while (std::getline(maps, line)) {
      const auto at = line.find("/dev/shm/");
      if (at != std::string::npos) {
        std::string path = line.substr(at);
        const auto del = path.find(" (deleted)");
        if (del != std::string::npos) path.resize(del);
        used.insert(path);
      }
    }
    std::error_code fd_ec;
    for (const auto& fd : fs::directory_iterator(proc.path() / "fd", fd_ec)) {
      std::error_code link_ec;
      const fs::path target = fs::read_symlink(fd.path(), link_ec);
      if (!link_ec && target.string().rfind("/dev/shm/", 0) == 0) used.insert(target.string());
    }
  }
  return used;
}

int remove_stale_shm(std::time_t since) {
  const std::set<std::string> used = shm_files_in_use();
  int removed = 0;
  for (const std::string& path : fastdds_shm_files()) {
    if (used.count(path)) continue;
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) continue;
    if (st.st_mtime < since && st.st_ctime < since) continue;  // not from this run
    if (::unlink(path.c_str()) == 0) ++removed;
  }
  return removed;
}

}  // namespace fdisim::launch
