// SPDX-License-Identifier: MIT
// The strict reader on its own, over YAML text held in the test.
#include <catch2/catch.hpp>

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <string>

#include "config/scenario.h"
#include "config/yaml_reader.h"
#include "tests/support/temp_dir.h"

using Catch::Matchers::Contains;
using fdisim::config::ConfigError;
using fdisim::config::MapReader;
using fdisim::config::Value;

namespace {

MapReader reader(const std::string& text) {
  const YAML::Node node = YAML::Load(text);
  return Value(node, node.Mark(), "mem.yaml", "").as_map();
}

// The error a callable throws; fails the test if it throws none.
template <class F>
ConfigError error_of(F&& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e;
  }
  FAIL("no ConfigError thrown");
  throw std::logic_error("unreachable");
}

}  // namespace

SCENARIO("MapReader reads typed values and reports file, line, column and key") {
  GIVEN("a map with nested values") {
    MapReader map =
        reader("a: 1\nb:\n  c: 2.5\n  d: true\nname: x-1\nseed: 18446744073709551615\n");
    THEN("values convert to their types") {
      CHECK(map.required<int>("a") == 1);
      MapReader b = map.map("b");
      CHECK(b.required<double>("c") == 2.5);
      CHECK(b.optional<bool>("d", false));
      CHECK(b.optional<int>("e", 7) == 7);
      b.finish();
      CHECK(map.value("name").as_name() == "x-1");
      CHECK(map.required<std::uint64_t>("seed") == 18446744073709551615ull);
      map.finish();
    }
    THEN("a key nobody asked about is rejected at its line, with the known keys") {
      (void)map.required<int>("a");
      const ConfigError e = error_of([&] { map.finish(); });
      CHECK(e.line() == 2);
      CHECK(e.column() == 1);
      CHECK(e.key() == "b");
      CHECK(std::string(e.what()) == "mem.yaml:2:1: b: unknown key 'b' (known keys: a)");
    }
    THEN("a missing required key is reported at its map (a block map: at the map's key)") {
      MapReader b = map.map("b");
      const ConfigError e = error_of([&] { (void)b.required<double>("f"); });
      CHECK(e.line() == 2);
      CHECK(e.key() == "b");
      CHECK_THAT(e.what(), Contains("missing required key 'f'"));
    }
    THEN("a nested wrong type names the whole key path and the text found") {
      MapReader b = map.map("b");
      const ConfigError e = error_of([&] { (void)b.required<int>("c"); });
      CHECK(std::string(e.what()) == "mem.yaml:3:6: b.c: expected an integer, found '2.5'");
    }
  }
}

TEST_CASE("Scalars are read strictly") {
  MapReader map = reader(
      "yes: yes\nquoted: '30'\nneg: -1\nbig: 3000000000\ninf: .inf\nplus: +2\nempty:\n"
      "list: [1]\nspace: a b\n");
  CHECK_THAT(error_of([&] { (void)map.required<bool>("yes"); }).what(),
             Contains("expected a boolean (true or false), found 'yes'"));
  CHECK_THAT(error_of([&] { (void)map.required<double>("quoted"); }).what(),
             Contains("expected a number, found the quoted string '30'"));
  CHECK_THAT(error_of([&] { (void)map.required<std::uint64_t>("neg"); }).what(),
             Contains("expected an unsigned 64-bit integer, found '-1'"));
  CHECK_THAT(error_of([&] { (void)map.required<int>("big"); }).what(),
             Contains("expected an integer in [-2147483648, 2147483647], found '3000000000'"));
  CHECK_THAT(error_of([&] { (void)map.required<double>("inf"); }).what(),
             Contains("expected a number, found '.inf'"));
  CHECK(map.required<int>("plus") == 2);
  CHECK(map.required<double>("plus") == 2.0);
  const ConfigError empty = error_of([&] { (void)map.required<double>("empty"); });
  CHECK(empty.line() == 7);  // the key's line: an empty value has no mark of its own
  CHECK_THAT(empty.what(), Contains("expected a number, found no value"));
  CHECK_THAT(error_of([&] { (void)map.required<std::string>("list"); }).what(),
             Contains("expected a string, found a sequence"));
  CHECK_THAT(error_of([&] { (void)map.value("space").as_name(); }).what(),
             Contains("expected a name of letters, digits, '_' or '-', found 'a b'"));
  CHECK(map.map("empty").optional<int>("x", 3) == 3);  // no value counts as an empty map
}

TEST_CASE("Bounds are checked and described") {
  using namespace fdisim::config;
  MapReader map = reader("zero: 0\nhalf: 0.5\n");
  CHECK_THAT(error_of([&] { (void)map.required<double>("zero", positive()); }).what(),
             Contains("expected a number > 0, found '0'"));
  CHECK_THAT(error_of([&] { (void)map.required<int>("zero", at_least(1)); }).what(),
             Contains("expected an integer >= 1, found '0'"));
  CHECK_THAT(error_of([&] { (void)map.required<double>("half", in_range(1, 2)); }).what(),
             Contains("expected a number in [1, 2], found '0.5'"));
  CHECK(map.required<double>("zero", non_negative()) == 0.0);
}

TEST_CASE("Duplicate keys, near-miss keys and merge keys are reported") {
  const ConfigError duplicate = error_of([] { reader("a: 1\nb: 2\na: 3\n"); });
  CHECK(std::string(duplicate.what()) ==
        "mem.yaml:3:1: a: duplicate key 'a' (first given at line 1)");

  MapReader typo = reader("noise: true\nrate_dividr: 2\n");
  (void)typo.optional<bool>("noise", true);
  (void)typo.optional<int>("rate_divider", 1);
  CHECK_THAT(error_of([&] { typo.finish(); }).what(),
             Contains("unknown key 'rate_dividr', did you mean 'rate_divider'? (known keys: "
                      "noise, rate_divider)"));

  MapReader merge = reader("<<: {a: 1}\n");
  CHECK_THAT(error_of([&] { merge.finish(); }).what(),
             Contains("YAML merge keys are not supported"));
}

TEST_CASE("Unit conversions read back bit-exactly") {
  using namespace fdisim::config;
  for (const double deg : {2.0, -25.0, 200.0, 0.1, 17.3, 1e-7, 89.99999}) {
    const double rad = from_file_units(deg, kDegToRad);
    CHECK(from_file_units(to_file_units(rad, kDegToRad), kDegToRad) == rad);
  }
  for (const std::int64_t ns :
       {std::int64_t{0}, std::int64_t{5'000'000}, std::int64_t{60'000'000'000},
        std::int64_t{123'456'789}, std::int64_t{999'999'999'999'999}}) {
    std::size_t used = 0;
    CHECK(seconds_to_ns(std::stod(format_seconds(ns), &used)) == ns);
  }
  CHECK(format_number(0.1) == "0.1");
  CHECK(format_number(300.0) == "300");
  CHECK(seconds_to_ns(0.1) == 100'000'000);
}

SCENARIO("only regular files of a sane size are read as configuration (issue 24)") {
  fdisim::testing::TempDir dir("inputs");
  // A FIFO blocked the reader for ever; /dev/zero grew it without limit.
  const std::string fifo = (dir.path / "pipe.yaml").string();
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  CHECK_THROWS_WITH(fdisim::config::read_yaml_file(fifo),
                    Catch::Contains(fifo) && Catch::Contains("found a FIFO"));
  CHECK_THROWS_WITH(fdisim::config::read_yaml_file("/dev/zero"),
                    Catch::Contains("found a character device"));
  CHECK_THROWS_WITH(fdisim::config::read_yaml_file(dir.path.string()),
                    Catch::Contains("found a directory"));
  const std::string big = dir.write("big.yaml", std::string(17u * 1024 * 1024, '#'));
  CHECK_THROWS_WITH(fdisim::config::read_yaml_file(big), Catch::Contains("at most 16777216"));
  // An aircraft named by a scenario: refused at the scenario's line, before it is opened.
  const std::string scenario = dir.write(
      "s.yaml", "name: s\naircraft: pipe.yaml\nduration_s: 1\nseed: 1\ncomponents: {plant: {}}\n");
  CHECK_THROWS_WITH(fdisim::config::load_scenario(scenario),
                    Catch::Contains("s.yaml:2:") && Catch::Contains("found a FIFO"));
}

namespace {

// read_yaml_file(path) in a child process bounded to 5 s and 1 GiB: 0 when it throws a
// ConfigError whose text holds `expected`, else 1 (another outcome), 2 (no error) or the signal
// that ended it (SIGALRM: a hang; the loop it replaced also allocated without limit).
int bounded_read(const std::string& path, const std::string& expected) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::alarm(5);
    const rlimit memory{1ul << 30, 1ul << 30};
    ::setrlimit(RLIMIT_AS, &memory);
    try {
      (void)fdisim::config::read_yaml_file(path);
      ::_exit(2);
    } catch (const ConfigError& e) {
      ::_exit(std::string(e.what()).find(expected) != std::string::npos ? 0 : 1);
    } catch (...) {
      ::_exit(1);
    }
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 100 + WTERMSIG(status);
}

}  // namespace

SCENARIO("a ',' at the top level is a syntax error, not a hang (tests/fuzz/fuzz_aircraft)") {
  fdisim::testing::TempDir dir("comma");
  // The fuzzer's input reduced: yaml-cpp's LoadAll looped for ever on each of these.
  CHECK(bounded_read(dir.write("comma.yaml", ","), "comma.yaml:1:1: YAML syntax error: a ','") ==
        0);
  CHECK(bounded_read(dir.write("after-map.yaml", "{a: 1},\n"),
                     "after-map.yaml:1:7: YAML syntax error: a ','") == 0);
  // Still refused as before: two documents, an empty file.
  CHECK(bounded_read(dir.write("two.yaml", "a: 1\n---\nb: 2\n"),
                     "expected one YAML document, found a second one here") == 0);
  CHECK(bounded_read(dir.write("empty.yaml", "# nothing\n"), "the file is empty") == 0);
  // And one document reads.
  const YAML::Node node = fdisim::config::read_yaml_file(dir.write("one.yaml", "a: 1\n"));
  CHECK(node["a"].as<int>() == 1);
}
