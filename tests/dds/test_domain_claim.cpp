// SPDX-License-Identifier: MIT
// launch::DomainClaim: claims exclude each other, wrap around the range, and end with release().
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>
#include <filesystem>

#include "dds/launch/domain_claim.h"

using fdisim::launch::DomainClaim;
namespace fs = std::filesystem;

namespace {

std::string fresh_dir() {
  const fs::path dir =
      fs::temp_directory_path() / ("fdisim-claim-test-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir.string();
}

}  // namespace

TEST_CASE("domain claims exclude each other and wrap around their range") {
  const std::string dir = fresh_dir();
  DomainClaim a = DomainClaim::claim(10, 12, 11, dir);
  DomainClaim b = DomainClaim::claim(10, 12, 11, dir);
  DomainClaim c = DomainClaim::claim(10, 12, 11, dir);
  REQUIRE(a.held());
  REQUIRE(b.held());
  REQUIRE(c.held());
  CHECK(a.domain() == 11);  // the hint first
  CHECK(b.domain() == 12);
  CHECK(c.domain() == 10);                                  // wrapped
  CHECK_FALSE(DomainClaim::claim(10, 12, 10, dir).held());  // all taken

  b.release();
  const DomainClaim again = DomainClaim::claim(10, 12, 10, dir);
  REQUIRE(again.held());
  CHECK(again.domain() == 12);
  fs::remove_all(dir);
}

TEST_CASE("a domain claimed by another process is skipped, and freed when it exits") {
  const std::string dir = fresh_dir();
  int ready[2], done[2];
  REQUIRE(::pipe(ready) == 0);
  REQUIRE(::pipe(done) == 0);
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    const DomainClaim mine = DomainClaim::claim(20, 21, 20, dir);
    const char ok = mine.held() && mine.domain() == 20 ? 'y' : 'n';
    if (::write(ready[1], &ok, 1) != 1) ::_exit(1);
    char go = 0;
    if (::read(done[0], &go, 1) != 1) ::_exit(1);
    ::_exit(0);  // no release(): the kernel drops the lock
  }
  char ok = 0;
  REQUIRE(::read(ready[0], &ok, 1) == 1);
  CHECK(ok == 'y');
  {
    const DomainClaim other = DomainClaim::claim(20, 21, 20, dir);
    REQUIRE(other.held());
    CHECK(other.domain() == 21);
  }
  const char go = 'g';
  REQUIRE(::write(done[1], &go, 1) == 1);
  int status = 0;
  REQUIRE(::waitpid(child, &status, 0) == child);
  const DomainClaim after = DomainClaim::claim(20, 21, 20, dir);
  REQUIRE(after.held());
  CHECK(after.domain() == 20);
  fs::remove_all(dir);
}
