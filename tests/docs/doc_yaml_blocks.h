// SPDX-License-Identifier: MIT
// The ```yaml blocks of a Markdown file, each with the reader its first line names.
#pragma once

#include <string>
#include <vector>

namespace fdisim::testing {

/// What a block is for, from its first line (the rule every doc follows):
///   `# scenario file`                    a whole scenario, as a file in deploy/scenarios/
///   `# aircraft file`                    a whole aircraft file, in deploy/aircraft/
///   `# campaign file`                    a whole campaign file, in deploy/campaigns/
///   `# fragment of: scenario [on FILE]`  merged into FILE (a path from the repository root;
///                                        default: the minimal scenario of the test)
///   `# fragment of: aircraft [on FILE]`  merged into FILE (default deploy/aircraft/smac-fdi.yaml)
/// Anything else is `unmarked`, which the test reports as a failure: no block goes unchecked.
struct YamlBlock {
  enum class Reader { unmarked, scenario, aircraft, campaign };
  std::string doc;   ///< the Markdown file, as given
  int line = 0;      ///< 1-based line of the block's first line (the marker)
  std::string text;  ///< the block, its fence's indentation removed
  Reader reader = Reader::unmarked;
  bool fragment = false;
  std::string base;    ///< FILE of `on FILE`, empty for the default
  std::string marker;  ///< the first line as written, for messages
};

/// Every ```yaml block of `markdown` (the text of file `doc`), in order. A fence may be
/// indented (a block inside a list); its closing fence is the next line that is ``` alone.
std::vector<YamlBlock> yaml_blocks(const std::string& markdown, const std::string& doc);

}  // namespace fdisim::testing
