// SPDX-License-Identifier: MIT
#pragma once

// The visitors that walk a library's field table (fields/field.h): read a YAML map into the
// struct strictly, write it back, and describe it (fdisim describe, docs/SCENARIO.md). A struct
// with a table needs no reader, writer or doc of its own.

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>
#include <Eigen/Core>

#include "config/yaml_reader.h"
#include "fields/field.h"

namespace fdisim::config {

Bounds bounds_of(const fields::Range& range);

namespace detail {
template <class T, class = void>
struct has_enum_names : std::false_type {};
template <class T>
struct has_enum_names<T, std::void_t<decltype(enum_names(T{}))>> : std::true_type {};
template <class E>
inline constexpr bool is_named_enum = std::is_enum_v<E>&& has_enum_names<E>::value;

std::string join_names(const std::vector<std::string>& names);

/// A value of T to read or describe an absent optional over (Eigen's is otherwise unset).
template <class T>
T blank() {
  if constexpr (std::is_base_of_v<Eigen::MatrixBase<T>, T>) {
    return T::Zero();
  } else {
    return T{};
  }
}
}  // namespace detail

/// The keys of a table, in visit order (a group's or a list's own key, not the keys inside).
class KeyCollector {
 public:
  explicit KeyCollector(std::vector<std::string>& keys) : keys_(keys) {}
  template <class T>
  void field(const fields::Field& f, T&) {
    keys_.emplace_back(f.name);
  }
  template <class S>
  void group(const fields::Field& f, S&) {
    keys_.emplace_back(f.name);
  }
  template <class S>
  void list(const fields::Field& f, std::vector<S>&) {
    keys_.emplace_back(f.name);
  }
  void elsewhere(const fields::Field& f) { keys_.emplace_back(f.name); }

 private:
  std::vector<std::string>& keys_;
};

/// Reads the keys of a table from a map (the map's finish() is the caller's: it may have keys
/// of its own). A key left out keeps the member's value, so read over defaults or a preset.
class FieldReader {
 public:
  explicit FieldReader(MapReader& map) : map_(map) {}

  void field(const fields::Field& f, bool& member);
  void field(const fields::Field& f, int& member);
  void field(const fields::Field& f, std::int64_t& member);
  void field(const fields::Field& f, double& member);
  void field(const fields::Field& f, std::string& member);
  void field(const fields::Field& f, std::vector<double>& member);
  void field(const fields::Field& f, std::vector<std::string>& member);
  void field(const fields::Field& f, Eigen::Vector3d& member);
  template <class E, std::enable_if_t<detail::is_named_enum<E>, int> = 0>
  void field(const fields::Field& f, E& member) {
    if (const std::optional<Value> v = get(f)) {
      fields::parse_name(v->as_choice(fields::names_list<E>(f.excluded)), member);
    }
  }
  /// Set when the key is given, else left as it is.
  template <class T>
  void field(const fields::Field& f, std::optional<T>& member) {
    if (!map_.find(f.name)) return;
    T value = member ? *member : detail::blank<T>();
    field(f, value);
    member = std::move(value);
  }
  template <class S>
  void group(const fields::Field& f, S& member) {
    if (f.holds_moved_keys) {
      std::vector<std::string> keys;
      KeyCollector collector(keys);
      visit_fields(collector, member);
      for (const std::string& key : keys) map_.moved(key, f.name);
    }
    if (std::optional<MapReader> sub = map_.optional_map(f.name)) {
      FieldReader reader(*sub);
      visit_fields(reader, member);
      sub->finish();
    }
  }
  /// Set (over a default S) when the key is given, else left as it is.
  template <class S>
  void group(const fields::Field& f, std::optional<S>& member) {
    if (!map_.find(f.name)) return;
    if (!member) member.emplace();
    group(f, *member);
  }
  /// Each item over a default-constructed S.
  template <class S>
  void list(const fields::Field& f, std::vector<S>& items) {
    const std::optional<Value> v = get(f);
    if (!v) return;
    items.clear();
    for (const Value& item : v->as_sequence()) {
      MapReader sub = item.as_map();
      S value{};
      FieldReader reader(sub);
      visit_fields(reader, value);
      sub.finish();
      items.push_back(std::move(value));
    }
  }
  void elsewhere(const fields::Field& f) { map_.find(f.name); }

 private:
  std::optional<Value> get(const fields::Field& f) {
    return f.required ? std::optional<Value>(map_.value(f.name)) : map_.find(f.name);
  }
  MapReader& map_;
};

/// Writes every key of a table into an open YAML map, in table order; the reader reads the
/// text back to the same values (numbers in the shortest exact form, in the file's unit).
class FieldWriter {
 public:
  explicit FieldWriter(YAML::Emitter& out) : out_(out) {}

  void field(const fields::Field& f, const bool& member);
  void field(const fields::Field& f, const int& member);
  void field(const fields::Field& f, const std::int64_t& member);
  void field(const fields::Field& f, const double& member);
  void field(const fields::Field& f, const std::string& member);
  void field(const fields::Field& f, const std::vector<double>& member);
  void field(const fields::Field& f, const std::vector<std::string>& member);
  void field(const fields::Field& f, const Eigen::Vector3d& member);
  template <class E, std::enable_if_t<detail::is_named_enum<E>, int> = 0>
  void field(const fields::Field& f, const E& member) {
    out_ << YAML::Key << f.name << YAML::Value << fields::name_of(member);
  }
  /// Left out when absent.
  template <class T>
  void field(const fields::Field& f, const std::optional<T>& member) {
    if (member) field(f, *member);
  }
  template <class S>
  void group(const fields::Field& f, S& member) {
    out_ << YAML::Key << f.name << YAML::Value << YAML::Flow << YAML::BeginMap;
    visit_fields(*this, member);
    out_ << YAML::EndMap;
  }
  /// Left out when absent.
  template <class S>
  void group(const fields::Field& f, std::optional<S>& member) {
    if (member) group(f, *member);
  }
  /// A block list of one-line maps.
  template <class S>
  void list(const fields::Field& f, std::vector<S>& items) {
    if (f.left_out_when_empty && items.empty()) return;
    out_ << YAML::Key << f.name << YAML::Value << YAML::BeginSeq;
    for (S& item : items) {
      out_ << YAML::Flow << YAML::BeginMap;
      visit_fields(*this, item);
      out_ << YAML::EndMap;
    }
    out_ << YAML::EndSeq;
  }
  void elsewhere(const fields::Field&) {}  // its own code writes it

 private:
  YAML::Emitter& out_;
};

/// One key of a table, as `fdisim describe` prints it and docs/SCENARIO.md lists it.
struct FieldDoc {
  std::string key;    ///< path within the map, e.g. "aileron.lambda_steps"
  std::string type;   ///< "number", "integer", "boolean", "string", "one of: a, b", ...
  std::string unit;   ///< of the file's value; "" none
  std::string value;  ///< the value, as YAML text
  std::string range;  ///< e.g. "> 0", "in [0, 1]"; "" unbounded
  std::string doc;
};

/// Collects a FieldDoc per key (a group's keys under "group.").
class FieldDescriber {
 public:
  explicit FieldDescriber(std::vector<FieldDoc>& rows, std::string prefix = "")
      : rows_(rows), prefix_(std::move(prefix)) {}

  template <class T>
  void field(const fields::Field& f, T& member) {
    add(f, type_of(f, member), text_of(f, member));
  }
  /// No default: absent unless given.
  template <class T>
  void field(const fields::Field& f, std::optional<T>& member) {
    add(f, type_of(f, member ? *member : detail::blank<T>()), member ? text_of(f, *member) : "");
  }
  void field(const fields::Field& f, std::int64_t& member) {
    const bool never = f.open_ended && member == std::numeric_limits<std::int64_t>::max();
    add(f, type_of(f, member), never ? "never" : text_of(f, member));
  }
  template <class S>
  void group(const fields::Field& f, S& member) {
    rows_.push_back({prefix_ + f.name, "map", "", "", "", f.doc});
    FieldDescriber sub(rows_, prefix_ + f.name + ".");
    visit_fields(sub, member);
  }
  template <class S>
  void group(const fields::Field& f, std::optional<S>& member) {
    S value = member.value_or(S{});
    group(f, value);
  }
  template <class S>
  void list(const fields::Field& f, std::vector<S>&) {
    rows_.push_back({prefix_ + f.name, "list of maps", "", "[]", "", f.doc});
    S item{};
    FieldDescriber sub(rows_, prefix_ + f.name + "[].");
    visit_fields(sub, item);
  }
  void elsewhere(const fields::Field& f) {
    rows_.push_back({prefix_ + f.name, "map", "", "", "", f.doc});
  }

 private:
  template <class T>
  static std::string text_of(const fields::Field& f, const T& member) {
    YAML::Emitter out;
    out << YAML::Flow << YAML::BeginMap;
    FieldWriter(out).field(f, member);
    out << YAML::EndMap;
    // "{name: value}" -> "value"
    const std::string text = out.c_str();
    const std::size_t start = text.find(": ") + 2;
    return text.substr(start, text.size() - start - 1);
  }
  static std::string type_of(const fields::Field& f, bool);
  static std::string type_of(const fields::Field& f, int);
  static std::string type_of(const fields::Field& f, std::int64_t);
  static std::string type_of(const fields::Field& f, double);
  static std::string type_of(const fields::Field& f, const std::string&);
  static std::string type_of(const fields::Field& f, const std::vector<double>&);
  static std::string type_of(const fields::Field& f, const std::vector<std::string>&);
  static std::string type_of(const fields::Field& f, const Eigen::Vector3d&);
  template <class E, std::enable_if_t<detail::is_named_enum<E>, int> = 0>
  static std::string type_of(const fields::Field& f, E) {
    return "one of: " + detail::join_names(fields::names_list<E>(f.excluded));
  }
  void add(const fields::Field& f, std::string type, std::string value);

  std::vector<FieldDoc>& rows_;
  std::string prefix_;
};

/// Reads the table's keys of `map` over `value` (map.finish() is left to the caller).
template <class S>
void read_fields(MapReader& map, S& value) {
  FieldReader reader(map);
  visit_fields(reader, value);
}

/// Every key of the table with its value.
template <class S>
std::vector<FieldDoc> describe_fields(S value) {
  std::vector<FieldDoc> rows;
  FieldDescriber describer(rows);
  visit_fields(describer, value);
  return rows;
}

/// A preset as describe shows it: the keys whose values differ from the first preset's.
struct PresetDoc {
  std::string name;
  std::string doc;
  std::vector<std::pair<std::string, std::string>> values;  ///< key, value text
};

/// The `params` of a kind with a table: what describe prints and how a scenario's params
/// resolve (every key written, the preset named).
struct ParamsTable {
  std::vector<FieldDoc> fields;    ///< with the default values (the first preset's)
  std::vector<PresetDoc> presets;  ///< empty: the kind has no presets
};

template <class S>
ParamsTable params_table(const std::vector<fields::Preset<S>>& presets) {
  ParamsTable table;
  table.fields = describe_fields(presets.front().value);
  std::vector<std::string> names;
  for (const fields::Preset<S>& p : presets) names.emplace_back(p.name);
  table.fields.insert(
      table.fields.begin(),
      FieldDoc{"preset", "one of: " + detail::join_names(names), "", presets.front().name, "",
               "the set of values the other keys override (presets below)"});
  for (const fields::Preset<S>& p : presets) {
    PresetDoc doc{p.name, p.doc, {}};
    const std::vector<FieldDoc> rows = describe_fields(p.value);
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (rows[i].value != table.fields[i + 1].value)
        doc.values.emplace_back(rows[i].key, rows[i].value);
    }
    table.presets.push_back(std::move(doc));
  }
  return table;
}

template <class S>
ParamsTable params_table(S defaults) {
  return ParamsTable{describe_fields(std::move(defaults)), {}};
}

/// The key `preset` (one of presets, default the first) and then the table's keys over it.
template <class S>
S read_preset_fields(MapReader& map, const std::vector<fields::Preset<S>>& presets,
                     std::string* chosen = nullptr) {
  S value = presets.front().value;
  if (chosen) *chosen = presets.front().name;
  if (const std::optional<Value> given = map.find("preset")) {
    std::vector<std::string> names;
    for (const fields::Preset<S>& p : presets) names.emplace_back(p.name);
    const std::string name = given->as_choice(names);
    for (const fields::Preset<S>& p : presets) {
      if (name == p.name) value = p.value;
    }
    if (chosen) *chosen = name;
  }
  read_fields(map, value);
  return value;
}

/// The resolved form of read_preset_fields: `preset` and every key of the table.
template <class S>
std::string write_preset_fields(const std::string& preset, S value) {
  YAML::Emitter out;
  out << YAML::BeginMap << YAML::Key << "preset" << YAML::Value << preset;
  FieldWriter writer(out);
  visit_fields(writer, value);
  out << YAML::EndMap;
  return out.c_str();
}

}  // namespace fdisim::config
