// SPDX-License-Identifier: MIT
// Every ```yaml block of README.md and docs/**/*.md is loaded by the reader its first line
// names (tests/docs/doc_yaml_blocks.h has the rule), from a file in a scratch copy of the
// repository's folders, so that its relative paths (../aircraft/..., ../sfdi/weights.txt)
// resolve as they would in deploy/. A block without a marker fails: none is skipped.
#include <catch2/catch.hpp>

#include "tests/docs/doc_yaml_blocks.h"
#include "tests/docs/yaml_merge.h"
#include "tests/support/temp_dir.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "app/campaign/campaign_file.h"
#include "config/config_error.h"
#include "config/scenario.h"

namespace fs = std::filesystem;
using fdisim::testing::merged;
using fdisim::testing::TempDir;
using fdisim::testing::yaml_blocks;
using fdisim::testing::YamlBlock;

namespace {

const fs::path kSource = FDISIM_SOURCE_DIR;

// What a scenario fragment is laid over when its marker names no file: the least a scenario
// needs, long enough for the docs' fault windows.
const char* const kMinimalScenario = R"(name: doc-snippet
aircraft: ../aircraft/smac-fdi.yaml
duration_s: 600
seed: 1
components:
  plant: {}
  sensors: {}
  autopilot: {}
  recorder: {}
)";
const char* const kDefaultAircraft = "deploy/aircraft/smac-fdi.yaml";

std::string read_file(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<fs::path> documents() {
  std::vector<fs::path> docs{kSource / "README.md"};
  for (const auto& entry : fs::recursive_directory_iterator(kSource / "docs")) {
    if (entry.is_regular_file() && entry.path().extension() == ".md") docs.push_back(entry.path());
  }
  std::sort(docs.begin() + 1, docs.end());
  return docs;
}

// The folder `relative` (from the repository root) inside `root`, made so that every sibling
// of it and of each folder above it is there too (as a link to the source's), and every entry
// of the source folder itself: a file written there sees what it would see in the source tree.
// Each folder on the way is a real folder of the scratch copy, never a link into the source,
// so that nothing is ever written into the source tree.
fs::path mirrored_folder(const fs::path& root, const fs::path& relative) {
  auto link_entries = [](const fs::path& from, const fs::path& to) {
    for (const auto& entry : fs::directory_iterator(from)) {
      const fs::path target = to / entry.path().filename();
      if (!fs::exists(fs::symlink_status(target))) fs::create_symlink(entry.path(), target);
    }
  };
  fs::path source = kSource;
  fs::path copy = root;
  for (const fs::path& part : relative) {
    link_entries(source, copy);
    source /= part;
    copy /= part;
    if (fs::is_symlink(fs::symlink_status(copy))) fs::remove(copy);
    fs::create_directories(copy);
  }
  link_entries(source, copy);
  const std::string real = fs::canonical(copy).string();
  const std::string scratch = fs::canonical(root).string() + "/";
  if (real.compare(0, scratch.size(), scratch) != 0) {
    throw std::logic_error("the scratch folder " + real + " is not inside " + scratch);
  }
  return copy;
}

struct Placed {
  fs::path file;  ///< where the block's document was written
  std::string what;
};

std::string default_folder(YamlBlock::Reader reader) {
  switch (reader) {
    case YamlBlock::Reader::scenario:
      return "deploy/scenarios";
    case YamlBlock::Reader::aircraft:
      return "deploy/aircraft";
    case YamlBlock::Reader::campaign:
      return "deploy/campaigns";
    case YamlBlock::Reader::unmarked:
      break;
  }
  return "";
}

// Writes the document the block stands for (the block itself, or the block merged into its
// base) into the mirrored folder of its base, under a name of its own.
Placed place(const YamlBlock& b, const fs::path& root, int index) {
  std::string folder = default_folder(b.reader);
  std::string text = b.text;
  std::string what = b.marker;
  if (b.fragment) {
    YAML::Node base;
    if (!b.base.empty()) {
      if (!fs::is_regular_file(kSource / b.base)) {
        throw std::runtime_error("the base file " + b.base + " does not exist");
      }
      base = YAML::LoadFile((kSource / b.base).string());
      folder = fs::path(b.base).parent_path().string();
    } else if (b.reader == YamlBlock::Reader::scenario) {
      base = YAML::Load(kMinimalScenario);
    } else {
      base = YAML::LoadFile((kSource / kDefaultAircraft).string());
    }
    YAML::Emitter out;
    out << merged(base, YAML::Load(b.text));
    if (!out.good()) throw std::runtime_error("cannot write the merged document");
    text = out.c_str();
  }
  const fs::path dir = mirrored_folder(root, folder);
  Placed p{dir / ("doc-snippet-" + std::to_string(index) + ".yaml"), what};
  std::ofstream(p.file) << text;
  return p;
}

void load(const YamlBlock& b, const fs::path& file) {
  switch (b.reader) {
    case YamlBlock::Reader::scenario:
      (void)fdisim::config::load_scenario(file.string());
      return;
    case YamlBlock::Reader::aircraft:
      (void)fdisim::config::load_aircraft(file.string());
      return;
    case YamlBlock::Reader::campaign:
      (void)fdisim::campaign::load_campaign(file.string());
      return;
    case YamlBlock::Reader::unmarked:
      break;
  }
}

// "" when the block loads; else why not.
std::string check(const YamlBlock& b, const fs::path& root, int index) {
  if (b.reader == YamlBlock::Reader::unmarked) {
    return "no reader named: the first line is '" + b.marker +
           "' (expected '# scenario file', '# fragment of: scenario [on FILE]', ...)";
  }
  try {
    const Placed p = place(b, root, index);
    load(b, p.file);
  } catch (const std::exception& e) {  // ConfigError, YAML::Exception, filesystem errors
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("yaml blocks: a marker names the reader, the fence's indentation is removed") {
  const std::string md =
      "text\n"
      "```yaml\n"
      "# scenario file\n"
      "name: x\n"
      "```\n"
      "- a list item:\n"
      "  ```yaml\n"
      "  # fragment of: scenario on deploy/scenarios/swap-smac-emmae.yaml\n"
      "  seed: 2\n"
      "  ```\n"
      "```yaml\n"
      "seed: 3\n"
      "```\n"
      "```sh\n"
      "not yaml\n"
      "```\n";
  const std::vector<YamlBlock> blocks = yaml_blocks(md, "x.md");
  REQUIRE(blocks.size() == 3);
  CHECK(blocks[0].line == 3);
  CHECK(blocks[0].reader == YamlBlock::Reader::scenario);
  CHECK_FALSE(blocks[0].fragment);
  CHECK(blocks[1].text ==
        "# fragment of: scenario on deploy/scenarios/swap-smac-emmae.yaml\nseed: 2\n");
  CHECK(blocks[1].fragment);
  CHECK(blocks[1].base == "deploy/scenarios/swap-smac-emmae.yaml");
  CHECK(blocks[2].reader == YamlBlock::Reader::unmarked);
  CHECK(yaml_blocks("# fragment of: scenario\n```yaml\n# fragment of: thing\n```\n", "y.md")
            .at(0)
            .reader == YamlBlock::Reader::unmarked);
}

TEST_CASE("yaml merge: maps key by key, lists and scalars whole") {
  const YAML::Node base = YAML::Load("{a: 1, m: {x: 1, y: 2}, l: [1, 2, 3]}");
  const YAML::Node out = merged(base, YAML::Load("{m: {y: 5, z: 6}, l: [9], b: 2}"));
  CHECK(out["a"].as<int>() == 1);
  CHECK(out["m"]["x"].as<int>() == 1);
  CHECK(out["m"]["y"].as<int>() == 5);
  CHECK(out["m"]["z"].as<int>() == 6);
  CHECK(out["l"].size() == 1);
  CHECK(out["b"].as<int>() == 2);
  CHECK(base["m"]["y"].as<int>() == 2);  // the base is left as it was
}

TEST_CASE("doc snippets: a block the reader refuses is reported") {
  TempDir root("doc-snippets");
  const auto bad = yaml_blocks(
      "```yaml\n# fragment of: scenario\ncomponents: {sensors: {nosie: true}}\n```\n", "bad.md");
  REQUIRE(bad.size() == 1);
  CHECK_THAT(check(bad[0], root.path, 0), Catch::Matchers::Contains("nosie"));
  const auto good = yaml_blocks(
      "```yaml\n# fragment of: scenario\ncomponents: {sensors: {noise: false}}\n```\n", "good.md");
  CHECK(check(good.at(0), root.path, 1).empty());
}

TEST_CASE("doc snippets: every yaml block of README.md and docs/ loads") {
  TempDir root("doc-snippets");
  int index = 0;
  int checked = 0;
  for (const fs::path& doc : documents()) {
    const std::string name = fs::relative(doc, kSource).string();
    for (const YamlBlock& b : yaml_blocks(read_file(doc), name)) {
      const std::string why = check(b, root.path, index++);
      ++checked;
      if (!why.empty()) FAIL_CHECK(b.doc << ":" << b.line << ": " << why);
    }
  }
  // docs/SCENARIO.md and the scheme pages alone hold more than this; fewer means the search broke.
  CHECK(checked >= 10);
  for (const auto& entry : fs::recursive_directory_iterator(kSource / "deploy")) {
    CHECK_FALSE(entry.path().filename().string().rfind("doc-snippet-", 0) == 0);
  }
}

TEST_CASE("the README stays a first screen: at most 200 lines (issue 18)") {
  std::ifstream in(kSource / "README.md");
  int lines = 0;
  for (std::string line; std::getline(in, line);) ++lines;
  CHECK(lines > 50);
  CHECK(lines <= 200);
}
