// SPDX-License-Identifier: MIT
#include "dds/launch/domain_claim.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>
#include <cerrno>
#include <cstdlib>

namespace fdisim::launch {

DomainClaim::DomainClaim(DomainClaim&& other) noexcept : fd_(other.fd_), domain_(other.domain_) {
  other.fd_ = -1;
  other.domain_ = -1;
}

DomainClaim& DomainClaim::operator=(DomainClaim&& other) noexcept {
  if (this != &other) {
    release();
    fd_ = other.fd_;
    domain_ = other.domain_;
    other.fd_ = -1;
    other.domain_ = -1;
  }
  return *this;
}

std::string DomainClaim::lock_dir() {
  const char* dir = std::getenv("FDISIM_DOMAIN_LOCK_DIR");
  return dir != nullptr && *dir != '\0' ? dir : "/tmp/fdisim-domains";
}

DomainClaim DomainClaim::claim(int first, int last, int start, const std::string& dir) {
  DomainClaim c;
  if (last < first) return c;
  ::mkdir(dir.c_str(), 01777);  // shared by every user of the host; exists is fine
  const int n = last - first + 1;
  const int offset = ((start - first) % n + n) % n;
  for (int i = 0; i < n; ++i) {
    const int domain = first + (offset + i) % n;
    const std::string path = dir + "/" + std::to_string(domain) + ".lock";
    // O_CLOEXEC: the launch's children must not hold the claim after the launch is gone.
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd < 0) continue;
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0) {
      c.fd_ = fd;
      c.domain_ = domain;
      return c;
    }
    ::close(fd);
  }
  return c;
}

DomainPortsLock::DomainPortsLock(int domain, const std::string& dir) {
  ::mkdir(dir.c_str(), 01777);
  const std::string path = dir + "/" + std::to_string(domain) + ".ports.lock";
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
  if (fd_ < 0) return;
  while (::flock(fd_, LOCK_EX) != 0) {
    if (errno != EINTR) {
      ::close(fd_);
      fd_ = -1;
      return;
    }
  }
}

DomainPortsLock::~DomainPortsLock() {
  if (fd_ >= 0) ::close(fd_);
}

void DomainClaim::release() {
  if (fd_ >= 0) ::close(fd_);  // closing the only descriptor drops the flock
  fd_ = -1;
  domain_ = -1;
}

}  // namespace fdisim::launch
