// SPDX-License-Identifier: MIT
// The file of a scenario, found by its name (the `name:` key, also the file's stem), so that a
// test names what it flies and not where the library keeps it: deploy/scenarios/ (the few a
// user flies first), deploy/sfdi/ (the SFDI tuning flight), tests/papers/<paper>/ (the papers'
// fixtures) and tests/scenarios/ (other test fixtures). tests/scenario-fingerprints.tsv lists
// them all.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace fdisim::testing {

inline std::string scenario_file(const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path root = FDISIM_SOURCE_DIR;
  std::vector<fs::path> folders = {root / "deploy" / "scenarios", root / "deploy" / "sfdi",
                                   root / "tests" / "scenarios"};
  for (const fs::directory_entry& paper : fs::directory_iterator(root / "tests" / "papers")) {
    if (paper.is_directory()) folders.push_back(paper.path());
  }
  std::vector<std::string> found;
  for (const fs::path& folder : folders) {
    const fs::path file = folder / (name + ".yaml");
    if (fs::is_regular_file(file)) found.push_back(file.string());
  }
  if (found.size() != 1) {
    throw std::runtime_error("scenario '" + name + "': expected one file of that name, found " +
                             std::to_string(found.size()));
  }
  return found.front();
}

}  // namespace fdisim::testing
