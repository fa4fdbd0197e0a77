// SPDX-License-Identifier: MIT
#pragma once

#include <string>

namespace CLI {
class App;
}

namespace fdisim::cli {

struct DescribeOptions {
  std::string name;        ///< a component or a diagnoser kind; empty: the index
  std::string scenario;    ///< load it first, so that its plugins' kinds are known
  bool markdown = false;   ///< the whole key reference as Markdown
  std::string update_doc;  ///< rewrite the key reference between its markers in this file
};

/// `fdisim describe [NAME]`: keys, types, defaults, units, ranges, docs and presets of a
/// component section or a diagnoser kind's params (components/config/describe.h).
CLI::App* add_describe_command(CLI::App& app, DescribeOptions& options);

/// Prints what the options ask for; exit 2 (std::invalid_argument) for an unknown name.
int run_describe_command(const DescribeOptions& options);

}  // namespace fdisim::cli
