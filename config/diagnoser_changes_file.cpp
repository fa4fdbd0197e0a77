// SPDX-License-Identifier: MIT
// `active_diagnoser:` and `diagnoser_changes:` (docs/SCENARIO.md, Swapping diagnosers).
#include <algorithm>
#include <stdexcept>

#include "config/diagnoser_changes.h"
#include "config/diagnoser_kinds.h"
#include "config/yaml_reader.h"

namespace fdisim::config {
namespace {

const DiagnoserSpec* find_spec(const Scenario& s, const std::string& name) {
  for (const DiagnoserSpec& d : s.diagnosers) {
    if (d.name == name) return &d;
  }
  return nullptr;
}

std::vector<std::string> initially_present(const Scenario& s) {
  std::vector<std::string> names;
  for (const DiagnoserSpec& d : s.diagnosers) {
    const auto first = std::find_if(s.diagnoser_changes.begin(), s.diagnoser_changes.end(),
                                    [&](const DiagnoserChangeSpec& c) { return c.name == d.name; });
    if (first == s.diagnoser_changes.end() || first->action != "add") names.push_back(d.name);
  }
  return names;
}

std::string initial_active(const Scenario& s, const std::vector<std::string>& initial) {
  if (!s.active_diagnoser.empty()) return s.active_diagnoser;
  return initial.empty() ? std::string() : initial.front();
}

runtime::MembershipChange to_change(const DiagnoserChangeSpec& c) {
  runtime::MembershipChange m;
  m.step = c.step;
  m.name = c.name;
  if (!runtime::parse_action(c.action, &m.action)) {
    throw std::invalid_argument("diagnoser change: unknown action '" + c.action + "'");
  }
  return m;
}

}  // namespace

std::int64_t change_step(const Scenario& s, std::int64_t t_ns, int divider) {
  const std::int64_t k = s.step_at_or_after(t_ns);
  return (k + divider - 1) / divider * divider;
}

runtime::Membership membership_of(const Scenario& s) {
  std::vector<std::pair<std::string, int>> defined;
  for (const DiagnoserSpec& d : s.diagnosers) defined.emplace_back(d.name, d.rate_divider);
  const std::vector<std::string> initial = initially_present(s);
  runtime::Membership m(defined, initial, initial_active(s, initial));
  for (const DiagnoserChangeSpec& c : s.diagnoser_changes) m.apply(to_change(c));
  return m;
}

namespace detail {

void read_diagnoser_changes(MapReader& root, Scenario& s) {
  std::vector<std::string> defined;
  for (const DiagnoserSpec& d : s.diagnosers) defined.push_back(d.name);
  std::optional<Value> active = root.find("active_diagnoser");
  if (active) {
    s.active_diagnoser = active->as_name();
    if (!find_spec(s, s.active_diagnoser)) {
      std::string list;
      for (const auto& n : defined) list += (list.empty() ? "" : ", ") + n;
      active->fail("unknown diagnoser '" + s.active_diagnoser +
                   "' (diagnosers: " + (list.empty() ? "none" : list) + ")");
    }
  }
  const std::vector<Value> items = root.sequence("diagnoser_changes");
  std::vector<std::pair<DiagnoserChangeSpec, Value>> read;
  for (const Value& item : items) {
    MapReader map = item.as_map();
    DiagnoserChangeSpec c;
    int given = 0;
    std::optional<Value> name_value;
    for (const char* action : {"add", "remove", "activate"}) {
      if (std::optional<Value> v = map.find(action)) {
        ++given;
        c.action = action;
        c.name = v->as_name();
        name_value = v;
      }
    }
    if (given != 1)
      map.fail("expected exactly one of add, remove, activate (with a diagnoser name)");
    const DiagnoserSpec* spec = find_spec(s, c.name);
    if (!spec) {
      std::string list;
      for (const auto& n : defined) list += (list.empty() ? "" : ", ") + n;
      name_value->fail(
          "unknown diagnoser '" + c.name +
          "' (a change may only name one of diagnosers: " + (list.empty() ? "none" : list) + ")");
    }
    const std::optional<Value> at_s = map.find("at_s");
    const std::optional<Value> at_step = map.find("at_step");
    if (at_s.has_value() == at_step.has_value()) map.fail("expected exactly one of at_s, at_step");
    if (at_s) {
      const double t = at_s->as<double>(in_range(0.0, 1e7));
      c.step = change_step(s, seconds_to_ns(t), spec->rate_divider);
    } else {
      c.step = at_step->as<std::int64_t>(in_range(0.0, 1e15));
      if (c.step % spec->rate_divider != 0) {
        at_step->fail("expected a step of diagnoser '" + c.name +
                      "' (a multiple of its rate divider " + std::to_string(spec->rate_divider) +
                      "), found " + std::to_string(c.step));
      }
    }
    if (c.step > s.steps()) {
      map.fail("step " + std::to_string(c.step) + " is after the run's last step " +
               std::to_string(s.steps()));
    }
    map.finish();
    read.emplace_back(c, item);
  }
  std::stable_sort(read.begin(), read.end(),
                   [](const auto& a, const auto& b) { return a.first.step < b.first.step; });
  for (const auto& entry : read) s.diagnoser_changes.push_back(entry.first);
  // Validate the whole schedule now, naming the item that cannot apply.
  std::vector<std::pair<std::string, int>> divs;
  for (const DiagnoserSpec& d : s.diagnosers) divs.emplace_back(d.name, d.rate_divider);
  const std::vector<std::string> initial = initially_present(s);
  std::unique_ptr<runtime::Membership> m;
  try {
    m = std::make_unique<runtime::Membership>(divs, initial, initial_active(s, initial));
  } catch (const std::invalid_argument& e) {
    (active ? *active : root.self()).fail(e.what());
  }
  for (const auto& [c, item] : read) {
    try {
      m->apply(to_change(c));
    } catch (const std::invalid_argument& e) {
      item.fail(e.what());
    }
  }
}

void write_diagnoser_changes(YAML::Emitter& out, const Scenario& s) {
  // Both only when given, so that other scenarios keep their text (and run id).
  if (!s.active_diagnoser.empty()) {
    out << YAML::Key << "active_diagnoser" << YAML::Value << YAML::DoubleQuoted
        << s.active_diagnoser;
  }
  if (s.diagnoser_changes.empty()) return;
  out << YAML::Key << "diagnoser_changes" << YAML::Value << YAML::BeginSeq;
  for (const DiagnoserChangeSpec& c : s.diagnoser_changes) {
    // The resolved step, exact: a replay applies each change at the very step it had.
    out << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "at_step" << YAML::Value << std::to_string(c.step);
    out << YAML::Key << c.action << YAML::Value << YAML::DoubleQuoted << c.name;
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
}

}  // namespace detail
}  // namespace fdisim::config
