// SPDX-License-Identifier: MIT
#include "tests/docs/doc_yaml_blocks.h"

#include <sstream>

namespace fdisim::testing {
namespace {

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

YamlBlock::Reader reader_named(const std::string& name) {
  if (name == "scenario") return YamlBlock::Reader::scenario;
  if (name == "aircraft") return YamlBlock::Reader::aircraft;
  if (name == "campaign") return YamlBlock::Reader::campaign;
  return YamlBlock::Reader::unmarked;
}

void read_marker(YamlBlock& b) {
  const std::string first = trim(b.text.substr(0, b.text.find('\n')));
  b.marker = first;
  const std::string whole_suffix = " file";
  if (first.rfind("# ", 0) == 0 && first.size() > 2 + whole_suffix.size() &&
      first.compare(first.size() - whole_suffix.size(), whole_suffix.size(), whole_suffix) == 0) {
    b.reader = reader_named(first.substr(2, first.size() - 2 - whole_suffix.size()));
    return;
  }
  const std::string fragment_prefix = "# fragment of: ";
  if (first.rfind(fragment_prefix, 0) != 0) return;
  std::istringstream words(first.substr(fragment_prefix.size()));
  std::string name, on, base, extra;
  words >> name >> on >> base >> extra;
  if (!extra.empty() || (!on.empty() && (on != "on" || base.empty()))) return;
  b.reader = reader_named(name);
  b.fragment = b.reader != YamlBlock::Reader::unmarked;
  b.base = base;
}

}  // namespace

std::vector<YamlBlock> yaml_blocks(const std::string& markdown, const std::string& doc) {
  std::vector<YamlBlock> blocks;
  std::istringstream in(markdown);
  std::string line;
  int number = 0;
  bool inside = false;
  std::size_t indent = 0;
  YamlBlock current;
  while (std::getline(in, line)) {
    ++number;
    const std::string t = trim(line);
    if (!inside) {
      if (t == "```yaml") {
        inside = true;
        indent = line.find('`');
        current = YamlBlock{};
        current.doc = doc;
        current.line = number + 1;
      }
      continue;
    }
    if (t == "```") {
      read_marker(current);
      blocks.push_back(current);
      inside = false;
      continue;
    }
    current.text += (line.size() >= indent && trim(line.substr(0, indent)).empty())
                        ? line.substr(indent)
                        : line;
    current.text += '\n';
  }
  if (inside) {  // an unclosed fence: keep it, unmarked, so that the test names it
    current.reader = YamlBlock::Reader::unmarked;
    current.marker = "(no closing fence)";
    blocks.push_back(current);
  }
  return blocks;
}

}  // namespace fdisim::testing
