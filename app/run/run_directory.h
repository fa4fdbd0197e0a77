// SPDX-License-Identifier: MIT
#pragma once

#include <string>

namespace fdisim::run {

/// A run directory that appears whole or not at all: everything is written into a sibling
/// `<dir>.partial-<pid>` which commit() renames into place; if the run fails first, the
/// partial directory is removed, so no half-written run directory is ever left. A process
/// killed outright (SIGKILL, or a signal fdisim does not catch) cannot remove its own: the next
/// RunDirectory in that folder sweeps it (sweep_dead_staging).
class RunDirectory {
 public:
  /// Sweeps the folder's dead staging folders; throws std::runtime_error if `final_path`
  /// exists and `replace` is false.
  RunDirectory(std::string final_path, bool replace);
  ~RunDirectory();
  RunDirectory(const RunDirectory&) = delete;
  RunDirectory& operator=(const RunDirectory&) = delete;

  /// Where to write while the run goes on.
  const std::string& staging() const { return staging_; }
  const std::string& final_path() const { return final_; }
  void commit();

 private:
  std::string final_;
  std::string staging_;
  bool replace_;
  bool committed_ = false;
};

/// Removes every `<name>.partial-<pid>` of `folder` ("" the current one) whose process no
/// longer exists.
void sweep_dead_staging(const std::string& folder);

/// `runs/<name>-<UTC yyyymmdd-hhmmss>` under the current directory.
std::string default_run_path(const std::string& scenario_name);

}  // namespace fdisim::run
