// SPDX-License-Identifier: MIT
// A run directory appears whole or not at all, and a killed run's staging folder does not
// outlive the next run in its folder.
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "app/run/run_directory.h"
#include "tests/support/temp_dir.h"

namespace fs = std::filesystem;

namespace {

// The pid of a child that has exited and been reaped: no process has it (until reused).
pid_t dead_pid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  int status = 0;
  ::waitpid(child, &status, 0);
  return child;
}

}  // namespace

SCENARIO("a dead run's staging folder is swept by the next run in its folder") {
  fdisim::testing::TempDir dir("run-dir");
  const fs::path dead = dir.path / ("old.partial-" + std::to_string(dead_pid()));
  const fs::path live = dir.path / ("other.partial-" + std::to_string(::getpid()));
  const fs::path unrelated = dir.path / "notes.partial-draft";
  for (const fs::path& p : {dead, live, unrelated}) fs::create_directories(p / "inside");
  {
    fdisim::run::RunDirectory run((dir.path / "new").string(), false);
    CHECK(fs::exists(run.staging()));
    CHECK_FALSE(fs::exists(dead));
    CHECK(fs::exists(live));  // a run still going on keeps its folder
    CHECK(fs::exists(unrelated));
  }
  // Not committed: nothing of it is left.
  CHECK_FALSE(fs::exists(dir.path / "new"));
  for (const fs::directory_entry& e : fs::directory_iterator(dir.path)) {
    CHECK(e.path().filename().string().rfind("new.partial-", 0) != 0);
  }
}
