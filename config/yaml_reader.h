// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "config/config_error.h"
#include "numerics/units.h"

namespace fdisim::model {
struct AircraftParams;
}

namespace fdisim::config {

/// Reads one YAML document from a file. Throws ConfigError when the file cannot be opened or
/// read, is empty, holds a syntax error (at yaml-cpp's mark) or more than one document.
YAML::Node read_yaml_file(const std::string& path);

/// The largest configuration file fdisim reads (a scenario, aircraft or campaign file is a few
/// kB; a bigger one is a mistake, e.g. a log file named by accident).
inline constexpr long long kMaxConfigFileBytes = 16ll * 1024 * 1024;

/// Throws ConfigError(path, ...) unless `path` is a regular file of at most
/// kMaxConfigFileBytes: a FIFO would block the reader for ever and a device such as /dev/zero
/// grow it without limit (issue 24). Checked without opening the file.
void check_config_file(const std::string& path);

/// The accepted range of a number, checked after conversion.
struct Bounds {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;  ///< min itself excluded
  bool max_open = false;  ///< max itself excluded

  bool contains(double x) const;
  std::string describe() const;  ///< " > 0", " >= 1", " in [-90, 90]" or "" (unbounded)
};
Bounds positive();                        ///< > 0
Bounds non_negative();                    ///< >= 0
Bounds at_least(double min);              ///< >= min
Bounds in_range(double min, double max);  ///< [min, max]

class MapReader;

/// One node of a file together with where it is (file, mark, key path), so that every error
/// raised about it names file, line, column and key.
///
/// A map may sit on a base: the same key path's map in a `base:` file (scenario_base.h). Its
/// MapReader then also offers the base's keys that this map does not set, each with the file
/// and line that wrote it, and a key both set to a map merges the same way, recursively; any
/// other value (scalar, sequence, empty) replaces the base's whole.
class Value {
 public:
  Value(YAML::Node node, YAML::Mark mark, std::string file, std::string path);

  /// This value on base (ignored unless both are maps).
  Value on_base(const Value& base) const;

  /// The scalar converted to T, strictly: bool accepts true/false only; int, std::int64_t and
  /// std::uint64_t accept decimal digits only; double accepts finite numbers only; numbers may
  /// not be quoted; std::string accepts any scalar. Numbers must lie within bounds.
  template <class T>
  T as(const Bounds& bounds = Bounds{}) const;
  /// A non-empty string of letters, digits, '_' and '-': safe in file names, topics, CSV headers.
  std::string as_name() const;
  /// A string that must be one of choices.
  std::string as_choice(const std::vector<std::string>& choices) const;
  /// A map; a key given without a value counts as an empty map.
  MapReader as_map() const;
  /// A sequence; a key given without a value counts as an empty sequence.
  std::vector<Value> as_sequence() const;

  bool is_scalar() const { return node_.IsScalar(); }
  bool is_map() const { return node_.IsMap(); }

  /// Throws ConfigError at this node.
  [[noreturn]] void fail(const std::string& message) const;

  const YAML::Node& node() const { return node_; }
  const YAML::Mark& mark() const { return mark_; }
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  int line() const { return mark_.line + 1; }  ///< 1-based, 0 if unknown

 private:
  [[noreturn]] void fail_expected(const std::string& expected) const;

  friend class MapReader;

  YAML::Node node_;
  YAML::Mark mark_;  // of the value; of its key when the value is empty
  std::string file_;
  std::string path_;
  std::shared_ptr<const Value> base_;  // a map's layer below, from a base file; may be null
};

template <>
bool Value::as<bool>(const Bounds&) const;
template <>
int Value::as<int>(const Bounds&) const;
template <>
std::int64_t Value::as<std::int64_t>(const Bounds&) const;
template <>
std::uint64_t Value::as<std::uint64_t>(const Bounds&) const;
template <>
double Value::as<double>(const Bounds&) const;
template <>
std::string Value::as<std::string>(const Bounds&) const;

/// A map read strictly: every key the caller asks about is known; finish() rejects the keys
/// that were never asked about, so typos cannot pass silently. Duplicate keys are rejected.
class MapReader {
 public:
  explicit MapReader(const Value& map);

  /// The value of key, if present.
  std::optional<Value> find(const std::string& key);
  /// The value of key; throws ConfigError at the map if it is missing.
  Value value(const std::string& key);

  template <class T>
  T required(const std::string& key, const Bounds& bounds = Bounds{}) {
    return value(key).as<T>(bounds);
  }
  template <class T>
  T optional(const std::string& key, T fallback, const Bounds& bounds = Bounds{}) {
    const std::optional<Value> v = find(key);
    return v ? v->as<T>(bounds) : fallback;
  }
  std::string choice(const std::string& key, const std::vector<std::string>& choices,
                     const std::string& fallback);
  MapReader map(const std::string& key) { return value(key).as_map(); }
  std::optional<MapReader> optional_map(const std::string& key);
  /// The sequence under key; empty if the key is absent.
  std::vector<Value> sequence(const std::string& key);

  /// key belongs under the sub-map `group` now (e.g. an option moved to `experimental`):
  /// finish() refuses it here with that hint instead of "unknown".
  void moved(const std::string& key, const std::string& group);

  /// Throws ConfigError at the first key nobody asked about, listing the known ones.
  /// noun names what the keys are ("key", "component").
  void finish(const std::string& noun = "key") const;

  /// Throws ConfigError at the map itself.
  [[noreturn]] void fail(const std::string& message) const { self_.fail(message); }
  const Value& self() const { return self_; }

 private:
  struct Entry {
    std::string key;
    YAML::Mark key_mark;
    YAML::Node value;
    std::string file;                   // the file that wrote this key (this map's or a base's)
    std::shared_ptr<const Value> base;  // the base's map under this key, when both are maps
    bool read = false;
  };

  void add_base_entries(const Value& base);
  Value value_of(const Entry& entry) const;
  void know(const std::string& key);

  Value self_;
  std::vector<Entry> entries_;
  std::vector<std::string> known_;
  std::vector<std::pair<std::string, std::string>> moved_;  // key, the group it is under now
};

/// Shortest decimal text that reads back as exactly x (std::to_chars).
std::string format_number(double x);

/// Unit conversions shared by reader and writer, so that a written file reads back bit-exactly.
double from_file_units(double file_value, double scale);  ///< file_value * scale
/// A file value f with from_file_units(f, scale) == si exactly when one exists (always for a
/// value that was read from a file), else the nearest.
double to_file_units(double si, double scale);

using numerics::kDegToRad;
/// Times in files are seconds; internally integer nanoseconds.
inline constexpr double kMaxTime_s = 1e6;     ///< keeps ns exact through a double
std::int64_t seconds_to_ns(double seconds);   ///< std::llround(seconds * 1e9)
std::string format_seconds(std::int64_t ns);  ///< text that seconds_to_ns() reads back as ns

/// The aircraft format (aircraft_file.cpp), shared with the scenario file, which may inline
/// an aircraft map in place of a path.
namespace detail {
model::AircraftParams read_aircraft(const Value& map);
void write_aircraft(YAML::Emitter& out, const model::AircraftParams& aircraft);
}  // namespace detail

}  // namespace fdisim::config
