// SPDX-License-Identifier: MIT
#include "dds/launch/shm_cleanup.h"

#include <sys/stat.h>
#include <unistd.h>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <limits>

namespace fdisim::launch {
namespace fs = std::filesystem;

namespace {

bool is_fastdds(const std::string& name) {
  return name.rfind("fastrtps_", 0) == 0 || name.rfind("sem.fastrtps_", 0) == 0 ||
         name.rfind("fast_datasharing_", 0) == 0;
}

// RTPS well-known ports (Fast DDS defaults): PB 7400, DG 250.
constexpr long kPortBase = 7400;
constexpr long kDomainGain = 250;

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

bool is_port_file_of_domain(const std::string& name, int domain) {
  std::string rest = name;
  if (rest.rfind("sem.", 0) == 0) rest.erase(0, 4);
  const std::string prefix = "fastrtps_port";
  if (rest.rfind(prefix, 0) != 0) return false;
  rest.erase(0, prefix.size());
  std::size_t digits = 0;
  while (digits < rest.size() && std::isdigit(static_cast<unsigned char>(rest[digits]))) ++digits;
  if (digits == 0 || digits > 6) return false;
  const std::string suffix = rest.substr(digits);
  const bool sem = name.rfind("sem.", 0) == 0;
  if (sem ? suffix != "_mutex" : !(suffix.empty() || suffix == "_el")) return false;
  const long port = std::stol(rest.substr(0, digits));
  const long first = kPortBase + kDomainGain * domain;
  return port >= first && port < first + kDomainGain;
}

int remove_stale_shm(std::time_t since, int domain) {
  std::set<std::string> candidates;
  for (const std::string& path : fastdds_shm_files()) {
    if (domain >= 0 && is_port_file_of_domain(fs::path(path).filename().string(), domain)) {
      candidates.insert(path);
      continue;
    }
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) continue;
    if (st.st_mtime < since && st.st_ctime < since) continue;  // not from this run
    candidates.insert(path);
  }
  // The candidates are listed before /proc is scanned, so a file created meanwhile is never
  // one, and a file that existed is already open or mapped by its creator (Fast DDS maps before
  // it closes).
  const std::set<std::string> used = shm_files_in_use();
  int removed = 0;
  for (const std::string& path : candidates) {
    if (!used.count(path) && ::unlink(path.c_str()) == 0) ++removed;
  }
  return removed;
}

int remove_stale_domain_ports(int domain) {
  // No other file is "from this run": only the domain's ports are candidates.
  return remove_stale_shm(std::numeric_limits<std::time_t>::max(), domain);
}

}  // namespace fdisim::launch
