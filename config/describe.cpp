// SPDX-License-Identifier: MIT
#include "config/describe.h"

#include <algorithm>
#include <stdexcept>

#include "config/component_fields.h"
#include "config/diagnoser_kinds.h"
#include "config/faults_file.h"

namespace fdisim::config {
namespace {

// The kinds that come with fdisim (diagnoser_builtin_kinds.cpp): the docs list these only.
const char* const kBuiltinKinds[] = {"emmae", "external", "mmae", "sfdi", "smac_fdi"};

std::string value_with_unit(const FieldDoc& f) {
  if (f.unit.empty() || f.value.empty() || f.value == "required") return f.value;
  return f.value + " " + f.unit;
}

std::string cell(std::string text) {
  // A Markdown table cell: no line breaks, no bare pipes.
  std::string out;
  for (char c : text) {
    if (c == '|') {
      out += "\\|";
    } else {
      out += c == '\n' ? ' ' : c;
    }
  }
  return out;
}

std::string code(const std::string& text) { return text.empty() ? "" : "`" + text + "`"; }

std::string markdown(const DescribedSection& s) {
  std::string md = "### `" + s.name + "` (`" + s.path + "`)\n\n" + s.what + "\n\n";
  if (s.table.fields.empty()) return md + "No table: see the kind's documentation.\n\n";
  md += "| key | type | unit | default | range | what |\n| --- | --- | --- | --- | --- | --- |\n";
  for (const FieldDoc& f : s.table.fields) {
    md += "| " + code(f.key) + " | " + cell(f.type) + " | " + cell(f.unit) + " | " +
          cell(code(f.value)) + " | " + cell(f.range) + " | " + cell(f.doc) + " |\n";
  }
  md += "\n";
  if (!s.table.presets.empty()) {
    md += "Presets (`preset:`; keys given beside it override the preset's):\n\n";
    for (std::size_t i = 0; i < s.table.presets.size(); ++i) {
      const PresetDoc& p = s.table.presets[i];
      md += "- `" + p.name + "`" + (i == 0 ? " (default)" : "") + ": " + p.doc;
      if (!p.values.empty()) {
        md += ". Differs in:";
        for (std::size_t j = 0; j < p.values.size(); ++j) {
          md += std::string(j == 0 ? " " : ", ") + "`" + p.values[j].first + ": " +
                p.values[j].second + "`";
        }
      }
      md += "\n";
    }
    md += "\n";
  }
  return md;
}

}  // namespace

std::vector<DescribedSection> component_sections() {
  return {
      {"trim", "initial.trim", "the straight-and-level trim the run starts from",
       params_table(model::TrimRequest{})},
      {"plant", "components.plant", "the aircraft, its actuators, faults and wind (required)",
       params_table(PlantConfig{})},
      {"sensors", "components.sensors",
       "the sensor suite; redundant sensors under `extra` (see Redundant sensors)",
       params_table(SensorsConfig{})},
      {"autopilot", "components.autopilot",
       "the autopilot; `reference` defaults to initial.trim, `gains` to control/autopilot.h",
       params_table(AutopilotConfig{})},
      {"mrac", "components.mrac", "the MRAC reconfiguration of one surface group (see MRAC)",
       params_table(MracConfig{})},
      {"recorder", "components.recorder", "the files of the run directory",
       params_table(RecorderConfig{})},
      {"wind", "wind", "still air when absent; constant wind, Dryden turbulence, gusts (WIND.md)",
       params_table(WindConfig{})},
      {"faults", "faults[]", "a surface fault: one surface in one fault mode (see Faults)",
       ParamsTable{detail::describe_faults(false), {}}},
      {"sensor_faults", "faults[]",
       "a sensor fault: `sensor` instead of `surface`, magnitudes in the channel's unit (see "
       "Sensor faults)",
       ParamsTable{detail::describe_faults(true), {}}},
      {"test_inputs", "test_inputs[]", "a sine added to one surface's command (see Test inputs)",
       params_table(TestInputSpec{})},
  };
}

std::vector<DescribedSection> diagnoser_sections() {
  std::vector<DescribedSection> sections;
  for (const std::string& name : diagnoser_kind_names()) {
    const DiagnoserKind* kind = find_diagnoser_kind(name);
    DescribedSection s{name, "diagnosers[].params", kind->description, {}};
    if (kind->params.table) s.table = kind->params.table();
    sections.push_back(std::move(s));
  }
  return sections;
}

std::optional<DescribedSection> find_section(const std::string& name) {
  for (DescribedSection& s : component_sections()) {
    if (s.name == name) return s;
  }
  for (DescribedSection& s : diagnoser_sections()) {
    if (s.name == name) return s;
  }
  return std::nullopt;
}

std::string describe_text(const DescribedSection& s) {
  std::string text = s.name + " (" + s.path + "): " + s.what + "\n";
  if (s.table.fields.empty()) return text + "  no field table: see the kind's documentation\n";
  text += "\n";
  for (const FieldDoc& f : s.table.fields) {
    text += "  " + f.key + (f.value.empty() ? "" : " = " + value_with_unit(f)) + "  (" + f.type +
            (f.range.empty() ? "" : ", " + f.range) + ")\n";
    if (!f.doc.empty()) text += "      " + f.doc + "\n";
  }
  if (!s.table.presets.empty()) {
    text += "\npresets:\n";
    for (std::size_t i = 0; i < s.table.presets.size(); ++i) {
      const PresetDoc& p = s.table.presets[i];
      text += "  " + p.name + (i == 0 ? " (default)" : "") + ": " + p.doc + "\n";
      for (const auto& [key, value] : p.values) text += "      " + key + ": " + value + "\n";
    }
  }
  return text;
}

std::string describe_index() {
  std::string text = "sections:\n";
  for (const DescribedSection& s : component_sections()) {
    text += "  " + s.name + std::string(12 - std::min<std::size_t>(11, s.name.size()), ' ') +
            s.what + "\n";
  }
  text += "diagnoser kinds:\n";
  for (const DescribedSection& s : diagnoser_sections()) {
    text += "  " + s.name + std::string(20 - std::min<std::size_t>(19, s.name.size()), ' ') +
            s.what + (s.table.fields.empty() ? " (no table)" : "") + "\n";
  }
  return text + "fdisim describe NAME prints its keys, defaults, units, ranges and presets.\n";
}

std::string key_reference_markdown() {
  std::string md =
      "Generated from the field tables (`fdisim describe NAME` prints the same); do not edit "
      "by hand.\n\n";
  for (const DescribedSection& s : component_sections()) md += markdown(s);
  for (const DescribedSection& s : diagnoser_sections()) {
    if (std::find(std::begin(kBuiltinKinds), std::end(kBuiltinKinds), s.name) !=
        std::end(kBuiltinKinds)) {
      md += markdown(s);
    }
  }
  return md;
}

std::string with_key_reference(const std::string& doc) {
  const std::size_t begin = doc.find(kKeyReferenceBegin);
  const std::size_t end = doc.find(kKeyReferenceEnd);
  if (begin == std::string::npos || end == std::string::npos || end < begin) {
    throw std::invalid_argument(std::string("expected the markers '") + kKeyReferenceBegin +
                                "' and '" + kKeyReferenceEnd + "'");
  }
  const std::size_t body = begin + std::string(kKeyReferenceBegin).size();
  return doc.substr(0, body) + "\n" + key_reference_markdown() + doc.substr(end);
}

}  // namespace fdisim::config
