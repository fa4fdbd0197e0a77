// SPDX-License-Identifier: MIT
// Configuration declared once: the generic reader, writer and describer over a field table,
// the enum name tables, the presets, `fdisim describe` and the generated key reference.
#include <catch2/catch.hpp>

#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "config/config_error.h"
#include "config/describe.h"
#include "config/diagnoser_kinds.h"
#include "config/diagnosers/mmae_setup.h"
#include "config/field_visitors.h"
#include "config/scenario.h"
#include "diagnosis/sfdi/sfdi_config.h"
#include "diagnosis/smac_fdi/smac_fdi_config.h"
#include "plant/sensor_fault.h"
#include "plant/surface_fault.h"

using namespace fdisim;

namespace {

enum class Colour { red, green };
fields::EnumNames<Colour> enum_names(Colour) {
  static constexpr fields::EnumName<Colour> kNames[] = {{Colour::red, "red"},
                                                        {Colour::green, "green"}};
  return fields::names_of(kNames);
}

struct Inner {
  int steps = 3;
};
template <class V>
void visit_fields(V& v, Inner& i) {
  v.field({"steps", "", "", fields::at_least(1)}, i.steps);
}

struct Sample {
  bool flag = false;
  bool source = false;
  double angle_rad = 0.5;
  std::string group = "aileron";
  Colour colour = Colour::red;
  std::vector<double> roots{-1.0};
  Eigen::Vector3d axis{1.0, 2.0, 3.0};
  Inner inner;
};
template <class V>
void visit_fields(V& v, Sample& s) {
  v.field({"flag", "", "a boolean"}, s.flag);
  v.field(fields::Field{"source", "", "a named boolean"}.named("vane", "accelerometer"), s.source);
  v.field(fields::Field{"angle_deg", "deg", "an angle", fields::in_range(-90, 90)}.scaled(
              3.14159265358979323846 / 180.0),
          s.angle_rad);
  v.field(fields::Field{"group", "", "a string choice"}.one_of({"aileron", "rudder"}), s.group);
  v.field({"colour", "", "an enum"}, s.colour);
  v.field({"roots", "1/s", "a list", fields::Range{-1e9, 0.0, false, true}}, s.roots);
  v.field({"axis", "", "three numbers", fields::positive()}, s.axis);
  v.group({"inner", "", "a sub-map"}, s.inner);
}

// A table whose option `steps` moved into its experimental group.
struct WithExperimental {
  double gain = 1.0;
  Inner tried;
};
template <class V>
void visit_fields(V& v, WithExperimental& w) {
  v.field({"gain", "", "an adopted key"}, w.gain);
  v.group(fields::experimental_group("options tried and not adopted"), w.tried);
}

config::MapReader map_of(const std::string& yaml, YAML::Node& keep) {
  keep = YAML::Load(yaml);
  return config::Value(keep, keep.Mark(), "x.yaml", "p").as_map();
}

Sample read(const std::string& yaml) {
  YAML::Node node;
  config::MapReader map = map_of(yaml, node);
  Sample s;
  config::read_fields(map, s);
  map.finish();
  return s;
}

std::string message_of(const std::string& yaml) {
  try {
    read(yaml);
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "";
}

template <class E>
void check_name_table() {
  std::set<std::string> names;
  for (const fields::EnumName<E>& n : enum_names(E{})) {
    E back{};
    CHECK(fields::parse_name(n.name, back));
    CHECK(back == n.value);
    CHECK(std::string(fields::name_of(n.value)) == n.name);
    CHECK(names.insert(n.name).second);  // unique
  }
}

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

SCENARIO("a field table reads, writes and describes its struct") {
  GIVEN("every kind of key") {
    const Sample s = read(
        "{flag: true, source: accelerometer, angle_deg: 30, group: rudder, colour: green, "
        "roots: [-2, -3], axis: [0.1, 0.2, 0.3], inner: {steps: 7}}");
    CHECK(s.flag);
    CHECK(s.source);
    CHECK(s.angle_rad == 30 * (3.14159265358979323846 / 180.0));
    CHECK(s.group == "rudder");
    CHECK(s.colour == Colour::green);
    CHECK(s.roots == std::vector<double>{-2.0, -3.0});
    CHECK(s.axis == Eigen::Vector3d(0.1, 0.2, 0.3));
    CHECK(s.inner.steps == 7);
    THEN("the writer's text reads back to the same values") {
      YAML::Emitter out;
      out << YAML::Flow << YAML::BeginMap;
      Sample copy = s;
      config::FieldWriter writer(out);
      visit_fields(writer, copy);
      out << YAML::EndMap;
      const Sample again = read(out.c_str());
      CHECK(again.angle_rad == s.angle_rad);
      CHECK(again.source == s.source);
      CHECK(again.colour == s.colour);
      CHECK(again.roots == s.roots);
      CHECK(again.inner.steps == 7);
      CHECK(std::string(out.c_str()).find("source: accelerometer") != std::string::npos);
    }
  }
  GIVEN("no keys") {
    const Sample s = read("{}");
    THEN("every member keeps its default") {
      CHECK(s.angle_rad == 0.5);
      CHECK(s.inner.steps == 3);
    }
  }
  GIVEN("bad values") {
    CHECK_THAT(message_of("{angle_deg: 100}"),
               Catch::Contains("x.yaml:1:13: p.angle_deg: expected a number in [-90, 90]"));
    CHECK_THAT(message_of("{colour: blue}"), Catch::Contains("expected one of: red, green"));
    CHECK_THAT(message_of("{source: yes}"), Catch::Contains("one of: vane, accelerometer"));
    CHECK_THAT(message_of("{axis: [1, 2]}"), Catch::Contains("expected a list of 3 numbers"));
    CHECK_THAT(message_of("{roots: [1]}"),
               Catch::Contains("expected a number in [-1000000000, 0)"));
    CHECK_THAT(message_of("{inner: {step: 2}}"),
               Catch::Contains("p.inner.step: unknown key 'step', did you mean 'steps'?"));
  }
  GIVEN("an unknown key") {
    THEN("the error lists the table's keys") {
      CHECK_THAT(message_of("{flg: true}"),
                 Catch::Contains("unknown key 'flg', did you mean 'flag'?") &&
                     Catch::Contains("known keys: flag, source, angle_deg, group, colour, roots, "
                                     "axis, inner"));
    }
  }
  GIVEN("the describer") {
    const std::vector<config::FieldDoc> rows = config::describe_fields(Sample{});
    REQUIRE(rows.size() == 9);  // eight keys and the sub-map's one
    CHECK(rows[2].key == "angle_deg");
    CHECK(rows[2].unit == "deg");
    CHECK(rows[2].range == "in [-90, 90]");
    CHECK(rows[1].type == "one of: vane, accelerometer");
    CHECK(rows[4].type == "one of: red, green");
    CHECK(rows[8].key == "inner.steps");
    CHECK(rows[8].value == "3");
  }
}

SCENARIO("a key moved into the experimental group is refused beside it, with where it went") {
  const auto read_experimental = [](const std::string& yaml) {
    YAML::Node node;
    config::MapReader map = map_of(yaml, node);
    WithExperimental w;
    config::read_fields(map, w);
    map.finish();
    return w;
  };
  const auto message = [&](const std::string& yaml) {
    try {
      read_experimental(yaml);
    } catch (const config::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CHECK(read_experimental("{gain: 2, experimental: {steps: 5}}").tried.steps == 5);
  CHECK(message("{gain: 2,\n steps: 5}") ==
        "x.yaml:2:2: p.steps: key 'steps' is experimental now: write it under experimental:");
  CHECK_THAT(message("{experimental: {stepz: 5}}"),
             Catch::Contains("p.experimental.stepz: unknown key 'stepz', did you mean 'steps'?"));
  // A group that is not marked keeps its keys to itself: its key beside it is just unknown.
  CHECK_THAT(message_of("{steps: 5}"), Catch::Contains("unknown key 'steps'"));
  const std::vector<config::FieldDoc> rows = config::describe_fields(WithExperimental{});
  REQUIRE(rows.size() == 3);
  CHECK(rows[1].key == "experimental");
  CHECK(rows[1].doc == "options tried and not adopted");
  CHECK(rows[2].key == "experimental.steps");
}

TEST_CASE("every enum name table names each value once") {
  check_name_table<plant::SurfaceFaultKind>();
  check_name_table<plant::SensorFaultKind>();
  check_name_table<plant::HardOverLimit>();
  check_name_table<plant::Waveform>();
  check_name_table<plant::SignalMode>();
  check_name_table<diagnosis::smac_fdi::ActuatorHealthEvaluator::Detector>();
  check_name_table<diagnosis::sfdi::ObserverVariant>();
  check_name_table<config::mmae_setup::BankModel>();
  // The published codes: the table lists the kinds in code order.
  CHECK(std::string(plant::surface_fault_kind_name(plant::SurfaceFaultKind::oscillating)) ==
        "oscillating");
  CHECK(std::string(plant::sensor_fault_kind_name(plant::SensorFaultKind::none)) == "none");
}

SCENARIO("SMAC-FDI's presets are values of its config, overridable key by key") {
  namespace sf = diagnosis::smac_fdi;
  const auto& presets = sf::smac_fdi_presets();
  REQUIRE(presets.size() == 3);
  CHECK(std::string(presets[0].name) == "robust");  // the default (issue 20)
  CHECK(std::string(presets[1].name) == "loop");
  CHECK(std::string(presets[2].name) == "paper");
  // The default is what the runs use: the kind reader's old literals are now the library's.
  CHECK(sf::ControllerTuning{}.elevator.lambda_steps == 8);
  const auto read_config = [&](const std::string& yaml) {
    YAML::Node node;
    config::MapReader map = map_of(yaml, node);
    const sf::SmacFdiConfig c = config::read_preset_fields(map, presets);
    map.finish();
    return c;
  };
  WHEN("the paper preset is named") {
    const sf::SmacFdiConfig c = read_config("{preset: paper}");
    CHECK(c.tuning.axis_threshold_radps == Eigen::Vector3d(0.03, 0.2, 0.5));
    CHECK(c.tuning.rudder.lambda_threshold_rad == 0.01);
    CHECK_FALSE(c.tuning.beta_from_accel);
  }
  WHEN("a key is given beside the preset") {
    const sf::SmacFdiConfig c = read_config("{preset: paper, beta_source: accelerometer}");
    CHECK(c.tuning.beta_from_accel);
    CHECK(c.tuning.axis_threshold_radps == Eigen::Vector3d(0.03, 0.2, 0.5));
  }
  WHEN("no preset is named") {
    const sf::SmacFdiConfig c = read_config("{}");
    CHECK(c.tuning.axis_threshold_radps == sf::ControllerTuning{}.axis_threshold_radps);
    CHECK(c.use_response);  // robust
    CHECK(c.detector.normalized);
  }
  WHEN("loop is named") {
    const sf::SmacFdiConfig c = read_config("{preset: loop}");
    CHECK_FALSE(c.use_response);
    CHECK_FALSE(c.detector.normalized);
  }
  WHEN("an unknown preset is named") {
    CHECK_THROWS_WITH(read_config("{preset: fast}"),
                      Catch::Contains("preset: expected one of: robust, loop, paper"));
  }
  THEN("the table shows what each preset changes") {
    const config::ParamsTable table = config::params_table(presets);
    CHECK(table.fields.front().key == "preset");
    CHECK(table.presets[0].values.empty());  // what the others change from the default's
    bool response = false;
    for (const auto& [key, value] : table.presets[1].values) {
      if (key == "response_test") response = value == "false";
    }
    CHECK(response);  // loop turns the response test off
    bool axis = false;
    for (const auto& [key, value] : table.presets[2].values) {
      if (key == "axis_threshold_radps") axis = value == "[0.03, 0.2, 0.5]";
    }
    CHECK(axis);
  }
}

TEST_CASE("fdisim describe: every built-in kind and component has a table") {
  for (const char* name : {"smac_fdi", "sfdi", "mmae", "emmae", "external", "trim", "plant",
                           "sensors", "autopilot", "mrac", "recorder", "wind"}) {
    INFO(name);
    const std::optional<config::DescribedSection> s = config::find_section(name);
    REQUIRE(s.has_value());
    CHECK_FALSE(s->table.fields.empty());
  }
  const std::string smac = config::describe_text(*config::find_section("smac_fdi"));
  CHECK_THAT(smac, Catch::Contains("elevator.lambda_steps = 8 diagnoser steps") &&
                       Catch::Contains("presets:") && Catch::Contains("paper"));
  CHECK_THAT(smac, Catch::Contains("experimental  (map)") &&
                       Catch::Contains("experimental.declare_needs_alarm = false") &&
                       Catch::Contains("experimental.adaptive_threshold_gain = 0"));
  CHECK_THAT(config::describe_text(*config::find_section("mmae")),
             Catch::Contains("experimental.rr_from_sensors = false"));
  // EMMAE's default preset is `robust` (issue 22), which takes R_r from the sensors.
  CHECK_THAT(config::describe_text(*config::find_section("emmae")),
             !Catch::Contains("experimental") && Catch::Contains("rr_from_sensors = true") &&
                 Catch::Contains("presets:") && Catch::Contains("paper"));
  const std::string sensors = config::describe_text(*config::find_section("sensors"));
  CHECK_THAT(sensors, Catch::Contains("sigma.gyro_radps = 0.08 rad/s"));
  const std::string wind = config::describe_text(*config::find_section("wind"));
  CHECK_THAT(wind, Catch::Contains("gusts[].start_s = required  (number") &&
                       Catch::Contains("gusts[].frame = body") && Catch::Contains("dryden  (map)"));
  CHECK_FALSE(config::find_section("nosuchkind").has_value());
}

TEST_CASE("docs/SCENARIO.md's key reference is the tables' (fdisim describe --update-doc)") {
  const std::string path = std::string(FDISIM_SOURCE_DIR) + "/docs/SCENARIO.md";
  const std::string doc = read_file(path);
  INFO("regenerate: fdisim describe --update-doc docs/SCENARIO.md");
  CHECK(config::with_key_reference(doc) == doc);
}

TEST_CASE("resolved diagnoser params: every key, read back to themselves") {
  const config::Scenario s = config::load_scenario(std::string(FDISIM_SOURCE_DIR) +
                                                   "/deploy/scenarios/swap-smac-emmae.yaml");
  const std::string text = config::resolved_diagnoser_params(s);
  CHECK_THAT(text, Catch::Contains("preset: loop") && Catch::Contains("lambda_steps: 8") &&
                       Catch::Contains("qp_actuators"));
  // The resolved params are params a kind reads, to the same resolved text.
  config::Scenario again = s;
  const YAML::Node resolved = YAML::Load(text);
  for (config::DiagnoserSpec& d : again.diagnosers) {
    YAML::Emitter out;
    out << YAML::Flow << resolved[d.name]["params"];
    d.params_yaml = out.c_str();
  }
  CHECK(config::resolved_diagnoser_params(again) == text);
}
