// SPDX-License-Identifier: MIT
#include "config/field_visitors.h"

#include <cmath>
#include <limits>

namespace fdisim::config {

Bounds bounds_of(const fields::Range& r) { return Bounds{r.min, r.max, r.min_open, r.max_open}; }

namespace detail {
std::string join_names(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& n : names) text += (text.empty() ? "" : ", ") + n;
  return text;
}
}  // namespace detail

namespace {

std::string length_text(const fields::Field& f) {
  return f.length > 0 ? "a list of " + std::to_string(f.length) + " " : "a list of ";
}

void check_length(const fields::Field& f, const Value& v, std::size_t n) {
  if (f.length > 0 && n != f.length) {
    v.fail("expected " + length_text(f) + "items, found " + std::to_string(n));
  }
}

}  // namespace

// ---- FieldReader ----

void FieldReader::field(const fields::Field& f, bool& member) {
  const std::optional<Value> v = get(f);
  if (!v) return;
  if (f.true_name) {
    member = v->as_choice({f.false_name, f.true_name}) == f.true_name;
  } else {
    member = v->as<bool>();
  }
}

void FieldReader::field(const fields::Field& f, int& member) {
  if (const std::optional<Value> v = get(f)) member = v->as<int>(bounds_of(f.range));
}

void FieldReader::field(const fields::Field& f, std::int64_t& member) {
  const std::optional<Value> v = get(f);
  if (!v) return;
  member = f.nanoseconds ? seconds_to_ns(v->as<double>(bounds_of(f.range)))
                         : v->as<std::int64_t>(bounds_of(f.range));
}

void FieldReader::field(const fields::Field& f, double& member) {
  if (const std::optional<Value> v = get(f)) {
    member = from_file_units(v->as<double>(bounds_of(f.range)), f.scale);
  }
}

void FieldReader::field(const fields::Field& f, std::string& member) {
  if (const std::optional<Value> v = get(f)) {
    if (f.is_name) {
      member = v->as_name();
    } else {
      member = f.choices.empty() ? v->as<std::string>() : v->as_choice(f.choices);
    }
  }
}

void FieldReader::field(const fields::Field& f, std::vector<double>& member) {
  const std::optional<Value> v = get(f);
  if (!v) return;
  const std::vector<Value> items = v->as_sequence();
  check_length(f, *v, items.size());
  member.clear();
  for (const Value& item : items) {
    member.push_back(from_file_units(item.as<double>(bounds_of(f.range)), f.scale));
  }
}

void FieldReader::field(const fields::Field& f, std::vector<std::string>& member) {
  const std::optional<Value> v = get(f);
  if (!v) return;
  const std::vector<Value> items = v->as_sequence();
  check_length(f, *v, items.size());
  member.clear();
  for (const Value& item : items) member.push_back(item.as<std::string>());
}

void FieldReader::field(const fields::Field& f, Eigen::Vector3d& member) {
  const std::optional<Value> v = get(f);
  if (!v) return;
  const std::vector<Value> items = v->as_sequence();
  if (items.size() != 3) {
    v->fail("expected a list of 3 numbers, found " + std::to_string(items.size()) + " items");
  }
  for (int i = 0; i < 3; ++i) {
    member[i] =
        from_file_units(items[static_cast<std::size_t>(i)].as<double>(bounds_of(f.range)), f.scale);
  }
}

// ---- FieldWriter ----

void FieldWriter::field(const fields::Field& f, const bool& member) {
  out_ << YAML::Key << f.name << YAML::Value;
  if (f.true_name) {
    out_ << (member ? f.true_name : f.false_name);
  } else {
    out_ << member;
  }
}

void FieldWriter::field(const fields::Field& f, const int& member) {
  out_ << YAML::Key << f.name << YAML::Value << member;
}

void FieldWriter::field(const fields::Field& f, const std::int64_t& member) {
  if (f.open_ended && member == std::numeric_limits<std::int64_t>::max()) return;
  out_ << YAML::Key << f.name << YAML::Value
       << (f.nanoseconds ? format_seconds(member) : std::to_string(member));
}

void FieldWriter::field(const fields::Field& f, const double& member) {
  out_ << YAML::Key << f.name << YAML::Value << format_number(to_file_units(member, f.scale));
}

void FieldWriter::field(const fields::Field& f, const std::string& member) {
  out_ << YAML::Key << f.name << YAML::Value;
  // A path may hold any character; a name or a choice cannot.
  if (f.choices.empty() && !f.is_name) out_ << YAML::DoubleQuoted;
  out_ << member;
}

void FieldWriter::field(const fields::Field& f, const std::vector<double>& member) {
  out_ << YAML::Key << f.name << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (double x : member) out_ << format_number(to_file_units(x, f.scale));
  out_ << YAML::EndSeq;
}

void FieldWriter::field(const fields::Field& f, const std::vector<std::string>& member) {
  out_ << YAML::Key << f.name << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const std::string& s : member) out_ << s;
  out_ << YAML::EndSeq;
}

void FieldWriter::field(const fields::Field& f, const Eigen::Vector3d& member) {
  out_ << YAML::Key << f.name << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (int i = 0; i < 3; ++i) out_ << format_number(to_file_units(member[i], f.scale));
  out_ << YAML::EndSeq;
}

// ---- FieldDescriber ----

std::string FieldDescriber::type_of(const fields::Field& f, bool) {
  return f.true_name ? std::string("one of: ") + f.false_name + ", " + f.true_name : "boolean";
}
std::string FieldDescriber::type_of(const fields::Field&, int) { return "integer"; }
std::string FieldDescriber::type_of(const fields::Field& f, std::int64_t) {
  return f.nanoseconds ? "number" : "integer";
}
std::string FieldDescriber::type_of(const fields::Field&, double) { return "number"; }
std::string FieldDescriber::type_of(const fields::Field& f, const std::string&) {
  if (f.is_name) return "name";
  return f.choices.empty() ? "string" : "one of: " + detail::join_names(f.choices);
}
std::string FieldDescriber::type_of(const fields::Field& f, const std::vector<double>&) {
  return length_text(f) + "numbers";
}
std::string FieldDescriber::type_of(const fields::Field& f, const std::vector<std::string>&) {
  return length_text(f) + "names";
}
std::string FieldDescriber::type_of(const fields::Field&, const Eigen::Vector3d&) {
  return "a list of 3 numbers";
}

void FieldDescriber::add(const fields::Field& f, std::string type, std::string value) {
  std::string range = bounds_of(f.range).describe();
  if (!range.empty() && range.front() == ' ') range.erase(0, 1);
  rows_.push_back({prefix_ + f.name, std::move(type), f.unit,
                   f.required       ? std::string("required")
                   : f.default_text ? std::string(f.default_text)
                                    : std::move(value),
                   std::move(range), f.doc});
}

}  // namespace fdisim::config
