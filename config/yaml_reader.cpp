// SPDX-License-Identifier: MIT
#include "config/yaml_reader.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <sstream>
#include <system_error>
#include <utility>

#include <sys/stat.h>

#include <yaml-cpp/eventhandler.h>

namespace fdisim::config {
namespace {

int one_based(int zero_based) { return zero_based >= 0 ? zero_based + 1 : 0; }

std::string join_path(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string join(const std::vector<std::string>& items) {
  std::string text;
  for (const std::string& item : items) text += (text.empty() ? "" : ", ") + item;
  return text;
}

// What a node holds, for "expected X, found Y".
std::string describe_found(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Sequence:
      return "a sequence";
    case YAML::NodeType::Scalar: {
      std::string text = node.Scalar();
      if (text.size() > 40) text = text.substr(0, 37) + "...";
      return (node.Tag() == "!" ? "the quoted string '" : "'") + text + "'";
    }
    default:
      return "no value";
  }
}

// Plain scalars only: a quoted "30" is a string, as every YAML 1.2 reader sees it.
bool is_plain_scalar(const YAML::Node& node) { return node.IsScalar() && node.Tag() == "?"; }

// std::from_chars takes '-' but not '+'; YAML allows either, once.
const char* skip_plus(const std::string& text) {
  const char* first = text.data();
  if (text.size() > 1 && first[0] == '+' && first[1] != '-' && first[1] != '+') ++first;
  return first;
}

template <class Number>
bool parse_number(const std::string& text, Number& out) {
  const char* last = text.data() + text.size();
  const auto [end, ec] = std::from_chars(skip_plus(text), last, out);
  return ec == std::errc() && end == last;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

}  // namespace

void check_config_file(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    throw ConfigError(path, std::string("cannot open file: ") + std::strerror(errno));
  }
  if (!S_ISREG(st.st_mode)) {
    const char* what = S_ISFIFO(st.st_mode)   ? "a FIFO"
                       : S_ISCHR(st.st_mode)  ? "a character device"
                       : S_ISBLK(st.st_mode)  ? "a block device"
                       : S_ISDIR(st.st_mode)  ? "a directory"
                       : S_ISSOCK(st.st_mode) ? "a socket"
                                              : "not a regular file";
    throw ConfigError(path, std::string("expected a regular file, found ") + what);
  }
  if (st.st_size > kMaxConfigFileBytes) {
    throw ConfigError(path, "the file has " + std::to_string(st.st_size) +
                                " bytes; a configuration file may have at most " +
                                std::to_string(kMaxConfigFileBytes));
  }
}

namespace {

// Where each document starts (YAML::Parser's events; the nodes themselves are not built).
struct DocumentStarts final : YAML::EventHandler {
  std::vector<YAML::Mark> marks;
  void OnDocumentStart(const YAML::Mark& mark) override { marks.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

}  // namespace

YAML::Node read_yaml_file(const std::string& path) {
  check_config_file(path);
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"),
                                                             &std::fclose);
  if (!file) throw ConfigError(path, std::string("cannot open file: ") + std::strerror(errno));
  std::string text;
  char buffer[8192];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, file.get())) > 0) {
    text.append(buffer, n);
    if (static_cast<long long>(text.size()) > kMaxConfigFileBytes) {  // grew while read
      throw ConfigError(path, "the file grew beyond " + std::to_string(kMaxConfigFileBytes) +
                                  " bytes while it was read");
    }
  }
  if (std::ferror(file.get())) {
    throw ConfigError(path, std::string("cannot read file: ") + std::strerror(errno));
  }

  // Documents are counted up to two, never all: yaml-cpp 0.7's LoadAll loops for ever,
  // allocating an empty document each turn, on a ',' outside a flow collection at the top level
  // (a file that is just ",", or "{a: 1},"): its parser starts a document there without taking
  // the token (found by tests/fuzz/fuzz_aircraft). Such a second document starts at the ','
  // (or where the first one did).
  DocumentStarts starts;
  YAML::Node document;
  try {
    std::istringstream in(text);
    YAML::Parser parser(in);
    while (starts.marks.size() < 2 && parser.HandleNextDocument(starts)) {
    }
    if (starts.marks.size() == 1) document = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(path, one_based(e.mark.line), one_based(e.mark.column), "",
                      "YAML syntax error: " + e.msg);
  }
  if (starts.marks.empty()) throw ConfigError(path, "the file is empty (expected a map of keys)");
  if (starts.marks.size() > 1) {
    const YAML::Mark& second = starts.marks[1];
    const auto at = static_cast<std::size_t>(second.pos);
    if (second.pos == starts.marks[0].pos || (at < text.size() && text[at] == ',')) {
      throw ConfigError(path, one_based(second.line), one_based(second.column), "",
                        "YAML syntax error: a ',' outside a flow collection ([...] or {...})");
    }
    throw ConfigError(path, one_based(second.line), one_based(second.column), "",
                      "expected one YAML document, found a second one here");
  }
  return document;
}

// ---- Bounds ----

bool Bounds::contains(double x) const {
  const bool above_min = min_open ? x > min : x >= min;
  const bool below_max = max_open ? x < max : x <= max;
  return above_min && below_max;
}

std::string Bounds::describe() const {
  const bool has_min = std::isfinite(min);
  const bool has_max = std::isfinite(max);
  if (has_min && has_max) {
    return std::string(" in ") + (min_open ? "(" : "[") + format_number(min) + ", " +
           format_number(max) + (max_open ? ")" : "]");
  }
  if (has_min) return (min_open ? " > " : " >= ") + format_number(min);
  if (has_max) return (max_open ? " < " : " <= ") + format_number(max);
  return "";
}

Bounds positive() { return Bounds{0.0, Bounds{}.max, true, false}; }
Bounds non_negative() { return Bounds{0.0, Bounds{}.max, false, false}; }
Bounds at_least(double min) { return Bounds{min, Bounds{}.max, false, false}; }
Bounds in_range(double min, double max) { return Bounds{min, max, false, false}; }

// ---- Value ----

Value::Value(YAML::Node node, YAML::Mark mark, std::string file, std::string path)
    : node_(std::move(node)), mark_(mark), file_(std::move(file)), path_(std::move(path)) {}

Value Value::on_base(const Value& base) const {
  Value layered = *this;
  if (node_.IsMap() && base.node_.IsMap()) layered.base_ = std::make_shared<const Value>(base);
  return layered;
}

void Value::fail(const std::string& message) const {
  throw ConfigError(file_, one_based(mark_.line), one_based(mark_.column), path_, message);
}

void Value::fail_expected(const std::string& expected) const {
  fail("expected " + expected + ", found " + describe_found(node_));
}

template <>
bool Value::as<bool>(const Bounds&) const {
  if (is_plain_scalar(node_)) {
    const std::string& s = node_.Scalar();
    if (s == "true" || s == "True" || s == "TRUE") return true;
    if (s == "false" || s == "False" || s == "FALSE") return false;
  }
  fail_expected("a boolean (true or false)");
}

template <>
std::int64_t Value::as<std::int64_t>(const Bounds& bounds) const {
  std::int64_t x = 0;
  if (!is_plain_scalar(node_) || !parse_number(node_.Scalar(), x) ||
      !bounds.contains(static_cast<double>(x))) {
    fail_expected("an integer" + bounds.describe());
  }
  return x;
}

template <>
int Value::as<int>(const Bounds& bounds) const {
  const std::int64_t x = as<std::int64_t>(bounds);
  const Bounds type_range =
      in_range(std::numeric_limits<int>::min(), std::numeric_limits<int>::max());
  if (!type_range.contains(static_cast<double>(x)))
    fail_expected("an integer" + type_range.describe());
  return static_cast<int>(x);
}

template <>
std::uint64_t Value::as<std::uint64_t>(const Bounds& bounds) const {
  std::uint64_t x = 0;
  if (!is_plain_scalar(node_) || !parse_number(node_.Scalar(), x) ||
      !bounds.contains(static_cast<double>(x))) {
    fail_expected("an unsigned 64-bit integer" + bounds.describe());
  }
  return x;
}

template <>
double Value::as<double>(const Bounds& bounds) const {
  double x = 0.0;
  if (!is_plain_scalar(node_) || !parse_number(node_.Scalar(), x) || !std::isfinite(x) ||
      !bounds.contains(x)) {
    fail_expected("a number" + bounds.describe());
  }
  return x;
}

template <>
std::string Value::as<std::string>(const Bounds&) const {
  if (!node_.IsScalar()) fail_expected("a string");
  return node_.Scalar();
}

std::string Value::as_name() const {
  const std::string name = as<std::string>();
  const bool ok = !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
  if (!ok) fail_expected("a name of letters, digits, '_' or '-'");
  return name;
}

std::string Value::as_choice(const std::vector<std::string>& choices) const {
  if (node_.IsScalar() &&
      std::find(choices.begin(), choices.end(), node_.Scalar()) != choices.end()) {
    return node_.Scalar();
  }
  fail_expected("one of: " + join(choices));
}

MapReader Value::as_map() const { return MapReader(*this); }

std::vector<Value> Value::as_sequence() const {
  std::vector<Value> items;
  if (node_.IsNull()) return items;
  if (!node_.IsSequence()) fail_expected("a sequence");
  for (std::size_t i = 0; i < node_.size(); ++i) {
    const YAML::Node item = node_[i];
    items.emplace_back(item, item.IsNull() ? mark_ : item.Mark(), file_,
                       path_ + "[" + std::to_string(i) + "]");
  }
  return items;
}

// ---- MapReader ----

MapReader::MapReader(const Value& map) : self_(map) {
  const YAML::Node& node = map.node();
  if (node.IsNull()) return;
  if (!node.IsMap()) map.fail("expected a map, found " + describe_found(node));
  for (auto it = node.begin(); it != node.end(); ++it) {
    const YAML::Node key = it->first;
    if (!key.IsScalar()) {
      throw ConfigError(map.file(), one_based(key.Mark().line), one_based(key.Mark().column),
                        map.path(), "expected a key name, found " + describe_found(key));
    }
    for (const Entry& earlier : entries_) {
      if (earlier.key == key.Scalar()) {
        throw ConfigError(map.file(), one_based(key.Mark().line), one_based(key.Mark().column),
                          join_path(map.path(), key.Scalar()),
                          "duplicate key '" + key.Scalar() + "' (first given at line " +
                              std::to_string(one_based(earlier.key_mark.line)) + ")");
      }
    }
    entries_.push_back(Entry{key.Scalar(), key.Mark(), it->second, map.file(), nullptr, false});
  }
  if (map.base_) add_base_entries(*map.base_);
}

void MapReader::add_base_entries(const Value& base) {
  const MapReader below(base);  // itself merged with the bases under it
  const std::size_t own = entries_.size();
  for (const Entry& inherited : below.entries_) {
    const auto set_here = std::find_if(entries_.begin(), entries_.begin() + own,
                                       [&](const Entry& e) { return e.key == inherited.key; });
    if (set_here == entries_.begin() + own) {
      entries_.push_back(inherited);
    } else if (set_here->value.IsMap() && inherited.value.IsMap()) {
      set_here->base = std::make_shared<const Value>(below.value_of(inherited));
    }
  }
}

Value MapReader::value_of(const Entry& entry) const {
  // An empty value has no useful mark of its own (yaml-cpp gives the next token's), and a
  // block map or sequence starts on the line below its key: point at the key for both.
  const bool block = (entry.value.IsMap() || entry.value.IsSequence()) &&
                     entry.value.Style() == YAML::EmitterStyle::Block;
  const YAML::Mark mark = entry.value.IsNull() || block ? entry.key_mark : entry.value.Mark();
  Value v(entry.value, mark, entry.file, join_path(self_.path(), entry.key));
  v.base_ = entry.base;
  return v;
}

void MapReader::know(const std::string& key) {
  if (std::find(known_.begin(), known_.end(), key) == known_.end()) known_.push_back(key);
}

std::optional<Value> MapReader::find(const std::string& key) {
  know(key);
  for (Entry& entry : entries_) {
    if (entry.key != key) continue;
    entry.read = true;
    return value_of(entry);
  }
  return std::nullopt;
}

Value MapReader::value(const std::string& key) {
  std::optional<Value> v = find(key);
  if (!v) {
    throw ConfigError(self_.file(), one_based(self_.mark().line), one_based(self_.mark().column),
                      self_.path(), "missing required key '" + key + "'");
  }
  return *v;
}

std::string MapReader::choice(const std::string& key, const std::vector<std::string>& choices,
                              const std::string& fallback) {
  const std::optional<Value> v = find(key);
  return v ? v->as_choice(choices) : fallback;
}

std::optional<MapReader> MapReader::optional_map(const std::string& key) {
  const std::optional<Value> v = find(key);
  if (!v) return std::nullopt;
  return v->as_map();
}

std::vector<Value> MapReader::sequence(const std::string& key) {
  const std::optional<Value> v = find(key);
  return v ? v->as_sequence() : std::vector<Value>{};
}

void MapReader::moved(const std::string& key, const std::string& group) {
  moved_.emplace_back(key, group);
}

void MapReader::finish(const std::string& noun) const {
  for (const Entry& entry : entries_) {
    if (entry.read) continue;
    const auto moved = std::find_if(moved_.begin(), moved_.end(),
                                    [&](const auto& m) { return m.first == entry.key; });
    if (moved != moved_.end()) {
      throw ConfigError(entry.file, one_based(entry.key_mark.line),
                        one_based(entry.key_mark.column), join_path(self_.path(), entry.key),
                        noun + " '" + entry.key + "' is " + moved->second +
                            " now: write it under " + moved->second + ":");
    }
    std::string message = "unknown " + noun + " '" + entry.key + "'";
    std::string closest;
    std::size_t best = 3;  // suggest only near misses, and never for a mostly different word
    for (const std::string& known : known_) {
      const std::size_t d = edit_distance(entry.key, known);
      if (d < best && 2 * d <= std::max(entry.key.size(), known.size())) best = d, closest = known;
    }
    if (!closest.empty()) message += ", did you mean '" + closest + "'?";
    if (entry.key == "<<") message += " (YAML merge keys are not supported)";
    message += " (known " + noun + "s: " + join(known_) + ")";
    throw ConfigError(entry.file, one_based(entry.key_mark.line), one_based(entry.key_mark.column),
                      join_path(self_.path(), entry.key), message);
  }
}

// ---- numbers and units ----

std::string format_number(double x) {
  char buffer[32];
  // Whole numbers in fixed notation ("1000000", not "1e+06"); both read back exactly.
  const bool whole = x == std::trunc(x) && std::abs(x) < 1e15;
  const auto [end, ec] =
      whole ? std::to_chars(buffer, buffer + sizeof buffer, x, std::chars_format::fixed)
            : std::to_chars(buffer, buffer + sizeof buffer, x);
  return ec == std::errc() ? std::string(buffer, end) : std::string("nan");
}

double from_file_units(double file_value, double scale) { return file_value * scale; }

double to_file_units(double si, double scale) {
  const double guess = si / scale;
  if (from_file_units(guess, scale) == si) return guess;
  // Rounding of si / scale can land a few ulps off the value the file held; search near it.
  double below = guess;
  double above = guess;
  for (int i = 0; i < 8; ++i) {
    below = std::nextafter(below, -std::numeric_limits<double>::infinity());
    above = std::nextafter(above, std::numeric_limits<double>::infinity());
    if (from_file_units(below, scale) == si) return below;
    if (from_file_units(above, scale) == si) return above;
  }
  return guess;
}

std::int64_t seconds_to_ns(double seconds) { return std::llround(seconds * 1e9); }

std::string format_seconds(std::int64_t ns) {
  // Below kMaxTime_s, ns < 2^53 and ns / 1e9 reads back exactly; check rather than trust.
  const double seconds = static_cast<double>(ns) / 1e9;
  double candidate = seconds;
  for (int i = 0; i < 8 && seconds_to_ns(candidate) != ns; ++i) {
    candidate = std::nextafter(candidate, seconds_to_ns(candidate) < ns
                                              ? std::numeric_limits<double>::infinity()
                                              : -std::numeric_limits<double>::infinity());
  }
  return format_number(seconds_to_ns(candidate) == ns ? candidate : seconds);
}

}  // namespace fdisim::config
