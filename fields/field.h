// SPDX-License-Identifier: MIT
#pragma once

// Configuration declared once. A library declares each configurable struct's fields in one
// function beside the struct,
//
//   template <class Visitor>
//   void visit_fields(Visitor& v, FaultDetector::Params& p) {
//     v.field({"lp1_hz", "Hz", "LP1 cut-off (Sec. 3.2.2)", fields::positive()}, p.f1_hz);
//     ...
//   }
//
// and every consumer is a visitor: the YAML reader and writer and `fdisim describe`
// (components/config/field_visitors.h), the generated key reference of docs/SCENARIO.md. A
// visitor has
//   field(const Field&, T& member)  for bool, int, double, std::string, an enum with a name
//                                   table (enum_names below), and the list types the consumer
//                                   knows (std::vector<double>, std::vector<std::string>,
//                                   Eigen::Vector3d)
//   group(const Field&, S& member)  a sub-map: visit_fields(visitor, member) under the key
//                                   (experimental_group() below: the options tried and not
//                                   adopted, kept apart from a scheme's adopted ones)
//   list(const Field&, std::vector<S>& items)  a list of such maps
//   elsewhere(const Field&)         a key of the map that code of its own reads and writes
//                                   (listed among the known keys and in the docs)
// and field() and group() also take an std::optional member: a key that may be absent, which
// the writer then leaves out.
//
// A table may depend on members visited before (the keys of a fault's kind follow `kind`): the
// reader sets them in visit order, so a visit function may branch on them.
// Nothing here knows YAML (algorithm libraries never include it): the descriptors are data.

#include <cstddef>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace fdisim::fields {

/// The accepted range of a number (each element of a list), in the file's unit.
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;  ///< min itself excluded
  bool max_open = false;  ///< max itself excluded
};
inline Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
inline Range non_negative() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
inline Range at_least(double min) {
  return {min, std::numeric_limits<double>::infinity(), false, false};
}
inline Range in_range(double min, double max) { return {min, max, false, false}; }
inline Range open_range(double min, double max) { return {min, max, true, true}; }

/// One key of a configuration map.
struct Field {
  const char* name;  ///< the key in the file
  const char* unit;  ///< of the file's value ("" none)
  const char* doc;   ///< one line: what it is, where it comes from
  Range range = {};  ///< numbers only
  /// member = file value * scale: a key in degrees (or Hz) over a member in radians (rad/s).
  double scale = 1.0;
  /// A bool written as one of two names (e.g. "vane" / "accelerometer"); nullptr: true/false.
  const char* false_name = nullptr;
  const char* true_name = nullptr;
  /// A list of fixed length (0: any length).
  std::size_t length = 0;
  /// The key must be given (no default).
  bool required = false;
  /// A string that must be one of these (empty: any string).
  std::vector<std::string> choices = {};
  /// An std::int64_t member holding integer nanoseconds of a file value in seconds.
  bool nanoseconds = false;
  /// A group whose keys were keys of the map around it once (e.g. `experimental`): the reader
  /// refuses them there with a hint to write them under the group.
  bool holds_moved_keys = false;
  /// With nanoseconds: INT64_MAX means "never" (absent in the file, left out by the writer).
  bool open_ended = false;
  /// A string that must be a name (letters, digits, '_', '-'), written unquoted.
  bool is_name = false;
  /// An enum's name that is not a choice in files ("none" of a fault kind).
  const char* excluded = nullptr;
  /// A list of maps left out by the writer when empty (so that files without it keep their text).
  bool left_out_when_empty = false;
  /// The default as docs say it, where the struct's value is not it (it depends on other keys).
  const char* default_text = nullptr;

  Field scaled(double s) const {
    Field f = *this;
    f.scale = s;
    return f;
  }
  Field named(const char* when_false, const char* when_true) const {
    Field f = *this;
    f.false_name = when_false;
    f.true_name = when_true;
    return f;
  }
  Field list_of(std::size_t n) const {
    Field f = *this;
    f.length = n;
    return f;
  }
  Field must_be_given() const {
    Field f = *this;
    f.required = true;
    return f;
  }
  Field in_nanoseconds() const {
    Field f = *this;
    f.nanoseconds = true;
    return f;
  }
  Field moved_here() const {
    Field f = *this;
    f.holds_moved_keys = true;
    return f;
  }
  Field one_of(std::vector<std::string> names) const {
    Field f = *this;
    f.choices = std::move(names);
    return f;
  }
  Field never_when_absent() const {
    Field f = in_nanoseconds();
    f.open_ended = true;
    return f;
  }
  Field a_name() const {
    Field f = *this;
    f.is_name = true;
    return f;
  }
  Field except(const char* enum_name) const {
    Field f = *this;
    f.excluded = enum_name;
    return f;
  }
  Field omitted_when_empty() const {
    Field f = *this;
    f.left_out_when_empty = true;
    return f;
  }
  Field defaults_to(const char* text) const {
    Field f = *this;
    f.default_text = text;
    return f;
  }
};

/// One entry of an enum's name table: the name in files, errors and docs.
template <class E>
struct EnumName {
  E value;
  const char* name;
};

/// An enum's name table. A library declares `inline EnumNames<E> enum_names(E)` beside the enum
/// (found by argument-dependent lookup), over a static array of EnumName<E>.
template <class E>
struct EnumNames {
  const EnumName<E>* data;
  std::size_t size;
  const EnumName<E>* begin() const { return data; }
  const EnumName<E>* end() const { return data + size; }
};
template <class E, std::size_t N>
constexpr EnumNames<E> names_of(const EnumName<E> (&table)[N]) {
  return {table, N};
}

/// The name of `value` ("unknown" if the table lacks it, which a test of each table rules out).
template <class E>
const char* name_of(E value) {
  for (const EnumName<E>& n : enum_names(E{})) {
    if (n.value == value) return n.name;
  }
  return "unknown";
}

/// The value named `name`; false if there is none.
template <class E>
bool parse_name(const std::string& name, E& value) {
  for (const EnumName<E>& n : enum_names(E{})) {
    if (name == n.name) {
      value = n.value;
      return true;
    }
  }
  return false;
}

/// Every name, in table order (for error messages and docs), but `excluded` (nullptr: none).
template <class E>
std::vector<std::string> names_list(const char* excluded = nullptr) {
  std::vector<std::string> names;
  for (const EnumName<E>& n : enum_names(E{})) {
    if (!excluded || std::string(n.name) != excluded) names.emplace_back(n.name);
  }
  return names;
}

/// The group `experimental` of a scheme's table: the options that were tried and not adopted
/// (issue 18), kept apart so that a scenario using one says so (`params: {experimental: {KEY:
/// VALUE}}`); the scheme's page names the measured reason of each. A key of the group written
/// beside it is refused with a hint.
inline Field experimental_group(const char* doc) {
  return Field{"experimental", "", doc}.moved_here();
}

/// Every value, in table order, but the one named `excluded`.
template <class E>
std::vector<E> values_list(const char* excluded = nullptr) {
  std::vector<E> values;
  for (const EnumName<E>& n : enum_names(E{})) {
    if (!excluded || std::string(n.name) != excluded) values.push_back(n.value);
  }
  return values;
}

/// A named set of values of a configuration struct, defined once in the scheme's library
/// (`preset: paper` in a scenario). The first of a scheme's presets is its default.
template <class P>
struct Preset {
  const char* name;
  const char* doc;  ///< one line: where the values come from
  P value;
};

}  // namespace fdisim::fields
