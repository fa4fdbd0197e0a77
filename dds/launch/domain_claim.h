// SPDX-License-Identifier: MIT
#pragma once

#include <string>

namespace fdisim::launch {

/// A DDS domain id held for the lifetime of the process (or until release()), so that
/// processes on this host that claim at the same time never get the same one: an exclusive,
/// non-blocking flock on `<dir>/<domain>.lock`. The kernel drops the lock when the process
/// exits, even by SIGKILL, so a crashed claimant never leaks its domain.
///
/// Every `fdisim launch` without --domain claims its domain this way, and so do the tests
/// that launch runs: two test suites (or a suite and a user's runs) on one host never share
/// a domain.
class DomainClaim {
 public:
  DomainClaim() = default;
  ~DomainClaim() { release(); }
  DomainClaim(DomainClaim&& other) noexcept;
  DomainClaim& operator=(DomainClaim&& other) noexcept;
  DomainClaim(const DomainClaim&) = delete;
  DomainClaim& operator=(const DomainClaim&) = delete;

  /// Claims the first free domain in [first, last], trying `first + (start - first) mod n`
  /// onwards (`start` spreads concurrent claimants, e.g. the pid). Returns an empty claim
  /// (`held()` false) when every domain of the range is taken or the lock folder is unusable.
  static DomainClaim claim(int first, int last, int start, const std::string& dir = lock_dir());

  /// The folder of the lock files: $FDISIM_DOMAIN_LOCK_DIR, else /tmp/fdisim-domains.
  static std::string lock_dir();

  bool held() const { return fd_ >= 0; }
  int domain() const { return domain_; }
  void release();

 private:
  int fd_ = -1;
  int domain_ = -1;
};

/// Held by a member while it removes its domain's dead shared-memory ports and creates its
/// participant (a blocking flock on <lock_dir>/<domain>.ports.lock): without it, one member's
/// sweep could list a dead port, find it unused, and unlink the live port that another member
/// had just created under the same name, and that member is then reached by nobody (seen in
/// the dead-ports launch test: "member(s) recorder did not join"). Best effort: without a
/// usable lock folder nothing is held.
class DomainPortsLock {
 public:
  explicit DomainPortsLock(int domain, const std::string& dir = DomainClaim::lock_dir());
  ~DomainPortsLock();
  DomainPortsLock(const DomainPortsLock&) = delete;
  DomainPortsLock& operator=(const DomainPortsLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace fdisim::launch
