// SPDX-License-Identifier: MIT
// The aircraft parameter file (deploy/aircraft/*.yaml); format reference: docs/SCENARIO.md.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "config/aircraft_terms.h"
#include "config/scenario.h"
#include "config/yaml_reader.h"
#include "model/surface_vector.h"

namespace fdisim::config {
namespace {

using model::AircraftParams;
using model::CoefficientTerms;
using model::SurfaceParams;

// One table per struct names each file key once, so the reader and the writer cannot drift.
template <class S>
struct NumberField {
  const char* key;
  double S::*member;
  bool required;
  Bounds bounds;       // in file units
  double scale = 1.0;  // file unit -> SI
};

const std::vector<NumberField<AircraftParams>>& aircraft_fields() {
  static const std::vector<NumberField<AircraftParams>> fields = {
      {"mass_kg", &AircraftParams::mass_kg, true, positive()},
      {"wing_area_m2", &AircraftParams::wing_area_m2, true, positive()},
      {"span_m", &AircraftParams::span_m, true, positive()},
      {"chord_m", &AircraftParams::chord_m, true, positive()},
      {"air_density_kgpm3", &AircraftParams::air_density_kgpm3, false, positive()},
      {"gravity_mps2", &AircraftParams::gravity_mps2, false, non_negative()},
  };
  return fields;
}

const std::vector<NumberField<model::ThrustParams>>& thrust_fields() {
  static const std::vector<NumberField<model::ThrustParams>> fields = {
      {"max_thrust_N", &model::ThrustParams::max_thrust_N, false, non_negative()},
      {"time_constant_s", &model::ThrustParams::time_constant_s, false, positive()},
  };
  return fields;
}

const std::vector<NumberField<SurfaceParams>>& effect_fields() {
  static const std::vector<NumberField<SurfaceParams>> fields = {
      {"dCX", &SurfaceParams::dCX, false, Bounds{}}, {"dCY", &SurfaceParams::dCY, false, Bounds{}},
      {"dCZ", &SurfaceParams::dCZ, false, Bounds{}}, {"dCl", &SurfaceParams::dCl, false, Bounds{}},
      {"dCm", &SurfaceParams::dCm, false, Bounds{}}, {"dCn", &SurfaceParams::dCn, false, Bounds{}},
  };
  return fields;
}

// Also the keys of actuator_defaults.
const std::vector<NumberField<SurfaceParams>>& actuator_fields() {
  static const std::vector<NumberField<SurfaceParams>> fields = {
      {"min_deg", &SurfaceParams::min_rad, false, in_range(-90.0, 90.0), kDegToRad},
      {"max_deg", &SurfaceParams::max_rad, false, in_range(-90.0, 90.0), kDegToRad},
      {"rate_limit_degps", &SurfaceParams::rate_limit_radps, false, positive(), kDegToRad},
      {"time_constant_s", &SurfaceParams::time_constant_s, false, positive()},
  };
  return fields;
}

using aircraft_terms::kCoefficients;
using aircraft_terms::kTerms;
using CoefficientKey = aircraft_terms::Coefficient;
using TermKey = aircraft_terms::Term;

const std::vector<std::string> kGroups = {"aileron", "elevator", "rudder"};

template <class S>
void read_fields(MapReader& map, S& target, const std::vector<NumberField<S>>& fields) {
  for (const NumberField<S>& f : fields) {
    const std::optional<Value> v = f.required ? map.value(f.key) : map.find(f.key);
    if (v) target.*f.member = from_file_units(v->as<double>(f.bounds), f.scale);
  }
}

template <class S>
void write_fields(YAML::Emitter& out, const S& source, const std::vector<NumberField<S>>& fields) {
  for (const NumberField<S>& f : fields) {
    out << YAML::Key << f.key << YAML::Value
        << format_number(to_file_units(source.*f.member, f.scale));
  }
}

Eigen::Matrix3d read_inertia(const Value& v) {
  const char* shape = "expected 3 rows of 3 numbers [kg m^2]";
  const std::vector<Value> rows = v.as_sequence();
  if (rows.size() != 3)
    v.fail(std::string(shape) + ", found " + std::to_string(rows.size()) + " rows");
  Eigen::Matrix3d inertia;
  std::vector<std::vector<Value>> cells;
  for (int i = 0; i < 3; ++i) {
    cells.push_back(rows[i].as_sequence());
    if (cells[i].size() != 3) {
      rows[i].fail(std::string(shape) + ", found a row of " + std::to_string(cells[i].size()));
    }
    for (int j = 0; j < 3; ++j)
      inertia(i, j) = cells[i][j].as<double>(i == j ? positive() : Bounds{});
  }
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < i; ++j) {
      if (inertia(i, j) != inertia(j, i)) {
        cells[i][j].fail("the inertia must be symmetric, but this is " +
                         format_number(inertia(i, j)) + " and [" + std::to_string(j) + "][" +
                         std::to_string(i) + "] is " + format_number(inertia(j, i)));
      }
    }
  }
  return inertia;
}

CoefficientTerms read_terms(MapReader map) {
  CoefficientTerms terms;
  for (const TermKey& t : kTerms) terms.*t.member = map.optional<double>(t.key, 0.0);
  map.finish("term");
  return terms;
}

void check_limits(MapReader& map, const SurfaceParams& s) {
  if (s.min_rad < s.max_rad) return;
  const std::string text = "max_deg (" + format_number(to_file_units(s.max_rad, kDegToRad)) +
                           ") must be greater than min_deg (" +
                           format_number(to_file_units(s.min_rad, kDegToRad)) + ")";
  const std::optional<Value> max = map.find("max_deg");
  if (max) max->fail(text);
  map.fail(text);
}

SurfaceParams read_surface(const Value& v, const SurfaceParams& defaults) {
  MapReader map = v.as_map();
  SurfaceParams s = defaults;
  s.name = map.value("name").as_name();
  s.group = map.value("group").as_choice(kGroups);
  read_fields(map, s, effect_fields());
  read_fields(map, s, actuator_fields());
  check_limits(map, s);
  map.finish();
  return s;
}

// validate() names the field in words; point at the key its message mentions, preferring
// a surface's name or index (most specific) and then the longest key name.
[[noreturn]] void rethrow_at_key(const std::invalid_argument& e, MapReader& root,
                                 const std::vector<Value>& surfaces,
                                 const std::vector<std::string>& surface_names) {
  const std::string message = e.what();
  std::optional<Value> best;
  std::size_t best_score = 0;
  const auto consider = [&](const std::string& needle, const std::optional<Value>& where,
                            std::size_t bonus) {
    if (!where || needle.empty() || message.find(needle) == std::string::npos) return;
    if (needle.size() + bonus > best_score) best_score = needle.size() + bonus, best = where;
  };
  const std::pair<const char*, const char*> kWords[] = {
      {"mass", "mass_kg"},
      {"inertia", "inertia_kgm2"},
      {"wing_area", "wing_area_m2"},
      {"span", "span_m"},
      {"chord", "chord_m"},
      {"density", "air_density_kgpm3"},
      {"gravity", "gravity_mps2"},
      {"force_axes", "force_axes"},
      {"thrust", "thrust"},
      {"surface", "surfaces"},
      {"name", "name"},
  };
  for (const auto& [word, key] : kWords) consider(word, root.find(key), 0);
  for (std::size_t i = 0; i < surfaces.size(); ++i) {
    consider("surfaces[" + std::to_string(i) + "]", surfaces[i], 100);
    consider("surfaces[" + surface_names[i] + "]", surfaces[i], 100);
    consider("'" + surface_names[i] + "'", surfaces[i], 100);
    consider(surface_names[i], surfaces[i], 50);
  }
  const Value& where = best ? *best : root.self();
  where.fail(message);
}

}  // namespace

namespace detail {

AircraftParams read_aircraft(const Value& v) {
  MapReader root = v.as_map();
  AircraftParams a;
  a.name = root.value("name").as_name();
  read_fields(root, a, aircraft_fields());
  a.inertia_B_kgm2 = read_inertia(root.value("inertia_kgm2"));
  a.force_axes = root.choice("force_axes", {"body", "wind"}, "body") == "wind"
                     ? model::ForceAxes::wind
                     : model::ForceAxes::body;

  MapReader coefficients = root.map("coefficients");
  for (const CoefficientKey& c : kCoefficients) {
    if (std::optional<Value> terms = coefficients.find(c.key))
      a.*c.member = read_terms(terms->as_map());
  }
  coefficients.finish("coefficient");

  if (std::optional<MapReader> thrust = root.optional_map("thrust")) {
    read_fields(*thrust, a.thrust, thrust_fields());
    thrust->finish();
  }

  SurfaceParams defaults;
  if (std::optional<MapReader> actuator = root.optional_map("actuator_defaults")) {
    read_fields(*actuator, defaults, actuator_fields());
    check_limits(*actuator, defaults);
    actuator->finish();
  }

  const Value surfaces_value = root.value("surfaces");
  const std::vector<Value> surfaces = surfaces_value.as_sequence();
  if (surfaces.empty() || surfaces.size() > static_cast<std::size_t>(model::kMaxSurfaces)) {
    surfaces_value.fail("expected 1 to " + std::to_string(model::kMaxSurfaces) +
                        " surfaces, found " + std::to_string(surfaces.size()));
  }
  std::vector<std::string> names;
  for (const Value& s : surfaces) {
    a.surfaces.push_back(read_surface(s, defaults));
    const std::string& name = a.surfaces.back().name;
    const auto earlier = std::find(names.begin(), names.end(), name);
    if (earlier != names.end()) {
      s.as_map().value("name").fail("duplicate surface name '" + name + "' (first given at line " +
                                    std::to_string(surfaces[earlier - names.begin()].line()) + ")");
    }
    names.push_back(name);
  }
  root.finish();

  try {
    a.validate();
  } catch (const std::invalid_argument& e) {
    rethrow_at_key(e, root, surfaces, names);
  }
  return a;
}

void write_aircraft(YAML::Emitter& out, const AircraftParams& a) {
  out << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << YAML::DoubleQuoted << a.name;
  write_fields(out, a, aircraft_fields());
  out << YAML::Key << "inertia_kgm2" << YAML::Value << YAML::BeginSeq;
  for (int i = 0; i < 3; ++i) {
    out << YAML::Flow << YAML::BeginSeq;
    for (int j = 0; j < 3; ++j) out << format_number(a.inertia_B_kgm2(i, j));
    out << YAML::EndSeq;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "force_axes" << YAML::Value
      << (a.force_axes == model::ForceAxes::wind ? "wind" : "body");

  // Terms left out are zero by definition (not a default that could change).
  out << YAML::Key << "coefficients" << YAML::Value << YAML::BeginMap;
  for (const CoefficientKey& c : kCoefficients) {
    out << YAML::Key << c.key << YAML::Value << YAML::Flow << YAML::BeginMap;
    for (const TermKey& t : kTerms) {
      const double x = a.*c.member.*t.member;
      if (x != 0.0 || std::signbit(x)) out << YAML::Key << t.key << YAML::Value << format_number(x);
    }
    out << YAML::EndMap;
  }
  out << YAML::EndMap;

  out << YAML::Key << "thrust" << YAML::Value << YAML::BeginMap;
  write_fields(out, a.thrust, thrust_fields());
  out << YAML::EndMap;

  // Each surface spelled out in full: no actuator_defaults needed to read it back.
  out << YAML::Key << "surfaces" << YAML::Value << YAML::BeginSeq;
  for (const SurfaceParams& s : a.surfaces) {
    out << YAML::BeginMap;
    out << YAML::Key << "name" << YAML::Value << YAML::DoubleQuoted << s.name;
    out << YAML::Key << "group" << YAML::Value << s.group;
    write_fields(out, s, effect_fields());
    write_fields(out, s, actuator_fields());
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::EndMap;
}

}  // namespace detail

AircraftParams load_aircraft(const std::string& path) {
  const YAML::Node node = read_yaml_file(path);
  return detail::read_aircraft(Value(node, node.Mark(), path, ""));
}

}  // namespace fdisim::config
