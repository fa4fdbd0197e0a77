// SPDX-License-Identifier: MIT
#include "app/cli/describe_command.h"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <CLI/CLI.hpp>

#include "config/describe.h"
#include "config/scenario.h"

namespace fdisim::cli {

CLI::App* add_describe_command(CLI::App& app, DescribeOptions& o) {
  CLI::App* c = app.add_subcommand(
      "describe", "Print the keys of a component or a diagnoser kind: defaults, units, presets");
  c->add_option("name", o.name,
                "A section (trim, plant, sensors, autopilot, mrac, recorder, wind) "
                "or a diagnoser kind (smac_fdi, ...); none: list them");
  c->add_option("--scenario", o.scenario, "Load this scenario first (its plugins' kinds)");
  c->add_flag("--markdown", o.markdown, "Print docs/SCENARIO.md's generated key reference");
  c->add_option("--update-doc", o.update_doc,
                "Rewrite the key reference between its markers in this file (docs/SCENARIO.md)");
  return c;
}

int run_describe_command(const DescribeOptions& o) {
  if (!o.scenario.empty()) config::load_scenario(o.scenario);
  if (!o.update_doc.empty()) {
    std::ifstream in(o.update_doc);
    if (!in) throw std::invalid_argument("cannot read " + o.update_doc);
    std::stringstream text;
    text << in.rdbuf();
    const std::string updated = config::with_key_reference(text.str());
    if (updated != text.str()) {
      std::ofstream out(o.update_doc, std::ios::trunc);
      out << updated;
      if (!out) throw std::runtime_error("cannot write " + o.update_doc);
      std::printf("%s: key reference updated\n", o.update_doc.c_str());
    } else {
      std::printf("%s: key reference already current\n", o.update_doc.c_str());
    }
    return 0;
  }
  if (o.markdown) {
    std::fputs(config::key_reference_markdown().c_str(), stdout);
    return 0;
  }
  if (o.name.empty()) {
    std::fputs(config::describe_index().c_str(), stdout);
    return 0;
  }
  const std::optional<config::DescribedSection> section = config::find_section(o.name);
  if (!section) {
    throw std::invalid_argument("describe: no component or diagnoser kind '" + o.name +
                                "'; `fdisim describe` lists them (a plugin's kind: add "
                                "--scenario FILE naming the plugin)");
  }
  std::fputs(config::describe_text(*section).c_str(), stdout);
  return 0;
}

}  // namespace fdisim::cli
