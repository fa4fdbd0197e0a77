// SPDX-License-Identifier: MIT
// A fresh folder under the system's temp folder for one test, removed with the object.
#pragma once

#include <catch2/catch.hpp>

#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace fdisim::testing {

struct TempDir {
  std::filesystem::path path;
  /// prefix names the folder (fdisim-<prefix>-XXXXXX) so that a leftover says whose it is.
  explicit TempDir(const std::string& prefix = "test") {
    std::string pattern =
        (std::filesystem::temp_directory_path() / ("fdisim-" + prefix + "-XXXXXX")).string();
    REQUIRE(mkdtemp(pattern.data()) != nullptr);
    path = pattern;
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  /// Writes `text` into `name` in the folder; returns its path.
  std::string write(const std::string& name, const std::string& text) const {
    const std::string file = (path / name).string();
    std::ofstream(file) << text;
    return file;
  }
};

}  // namespace fdisim::testing
