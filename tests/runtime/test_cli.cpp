// SPDX-License-Identifier: MIT
// The `fdisim` command line: a run directory appears whole, bad input exits 2 with one clear
// message and leaves nothing behind.
#include <catch2/catch.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

#include "app/run/output_estimate.h"
#include "config/scenario.h"

namespace fs = std::filesystem;

namespace {

struct Result {
  int exit_code;
  std::string output;  // stdout and stderr
};

// A shell command line, its stdout and stderr together.
Result run_shell(const std::string& command) {
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  REQUIRE(pipe != nullptr);
  std::string output;
  std::array<char, 4096> buffer;
  while (std::fgets(buffer.data(), buffer.size(), pipe)) output += buffer.data();
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

Result run_fdisim(const std::string& args) {
  return run_shell(std::string(FDISIM_EXE) + " " + args);
}

// `script` run by sh -c, quoted for it.
Result fdisim_shell(const std::string& script) {
  std::string quoted = "'";
  for (char c : script) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return run_shell("sh -c " + quoted + "'");
}

/// A scratch folder removed at the end of the test, whatever happens.
struct ScratchDir {
  fs::path path;
  ScratchDir() : path(fs::temp_directory_path() / ("fdisim-cli-" + std::to_string(::getpid()))) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~ScratchDir() { fs::remove_all(path); }
};

std::string scenario(const char* name) {
  return std::string(FDISIM_SOURCE_DIR) + "/deploy/scenarios/" + name;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

SCENARIO("fdisim run writes a complete run directory") {
  ScratchDir scratch;
  const fs::path out = scratch.path / "run";
  const Result r =
      run_fdisim("run " + scenario("straight-and-level.yaml") + " --out " + out.string());
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  for (const char* file : {"scenario.yaml", "manifest.json", "summary.json", "aircraft_state.csv",
                           "surface_deflections.csv", "actuator_commands.csv",
                           "sensor_readings.csv", "fault_truth.csv"}) {
    CHECK(fs::exists(out / file));
  }
  const std::string summary = read(out / "summary.json");
  for (const char* key :
       {"\"steps\": 60000", "\"sim_time_s\": 300", "\"wall_time_s\"", "\"fingerprint\""}) {
    CHECK(summary.find(key) != std::string::npos);
  }
  CHECK(read(out / "aircraft_state.csv").rfind("t_s,step,", 0) == 0);
  AND_WHEN("the resolved scenario is run again") {
    const Result again = run_fdisim("run " + (out / "scenario.yaml").string() + " --out " +
                                    (scratch.path / "again").string());
    REQUIRE(again.exit_code == 0);
    THEN("it gives the same fingerprint") {
      const auto fingerprint = [](const std::string& json) {
        const auto at = json.find("\"fingerprint\"");
        return json.substr(at, 40);
      };
      CHECK(fingerprint(read(scratch.path / "again" / "summary.json")) == fingerprint(summary));
    }
  }
  AND_WHEN("the same --out is used again without --force") {
    const Result again =
        run_fdisim("run " + scenario("straight-and-level.yaml") + " --out " + out.string());
    THEN("it refuses with exit code 2") {
      CHECK(again.exit_code == 2);
      CHECK_THAT(again.output, Catch::Contains("already exists"));
    }
  }
}

SCENARIO("bad scenario input stops with exit code 2 and leaves no run directory") {
  ScratchDir scratch;
  const fs::path bad = scratch.path / "bad.yaml";
  {
    std::ofstream f(bad);
    f << "name: bad\naircraft: " << FDISIM_SOURCE_DIR << "/deploy/aircraft/smac-fdi.yaml\n"
      << "duration_s: 10\nbase_rate_hz: 200\nseed: 1\n"
      << "initial: {trim: {airspeed_mps: 30, altitude_m: 100, heading_deg: 0}}\n"
      << "components:\n  plant: {}\n  sensors: {nosie: true}\n";
  }
  const fs::path out = scratch.path / "run";
  const Result r = run_fdisim("run " + bad.string() + " --out " + out.string());
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.output, Catch::Contains("bad.yaml:9") && Catch::Contains("nosie"));
  CHECK_FALSE(fs::exists(out));
  for (const auto& entry : fs::directory_iterator(scratch.path)) {
    CHECK(entry.path().filename().string().find("partial") == std::string::npos);
  }
  WHEN("the scenario file does not exist") {
    const Result missing = run_fdisim("run " + (scratch.path / "nope.yaml").string());
    CHECK(missing.exit_code == 2);
    CHECK_THAT(missing.output, Catch::Contains("nope.yaml"));
  }
}

SCENARIO("a run that fails half-way is kept, saying where and why, and exits 1") {
  ScratchDir scratch;
  // A roll-rate drift of 1e308 deg/s: the reading overflows to infinity about 103 s in.
  const fs::path file = scratch.path / "drift.yaml";
  std::ofstream(file) << "base: " << scenario("straight-and-level.yaml")
                      << "\nname: drift-to-infinity\nduration_s: 120\nfaults:\n"
                         "  - {sensor: p, kind: drift, rate: 1e308, start_s: 2}\n";
  const fs::path out = scratch.path / "run";
  const Result r = run_fdisim("run " + file.string() + " --out " + out.string() + " -q");
  INFO(r.output);
  CHECK(r.exit_code == 1);
  CHECK(r.output.find("sensors: step 21001: sensor_readings: gyro_p_radps = inf") !=
        std::string::npos);
  const std::string summary = read(out / "summary.json");
  CHECK(summary.find("\"verdict\": \"failed\"") != std::string::npos);
  CHECK(summary.find("\"failed_component\": \"sensors\"") != std::string::npos);
  CHECK(summary.find("\"last_complete_step\": 21000") != std::string::npos);
  CHECK(fs::exists(out / "scenario.yaml"));
  CHECK(fs::file_size(out / "aircraft_state.csv") > 1000);
  for (const auto& e : fs::directory_iterator(scratch.path)) {
    CHECK(e.path().filename().string().find(".partial-") == std::string::npos);
  }
}

SCENARIO("SIGTERM or SIGINT of fdisim run keeps the directory as interrupted, exit 130") {
  ScratchDir scratch;
  const fs::path file = scratch.path / "long.yaml";
  std::ofstream(file) << "base: " << scenario("straight-and-level.yaml")
                      << "\nname: long\nduration_s: 50000\n";
  for (const char* signal : {"TERM", "INT"}) {
    const fs::path out = scratch.path / (std::string("run-") + signal);
    // sh starts it in the background, waits for its staging folder (the handlers are in place
    // before it exists), lets it run a little and signals it. (sh gives a background job SIGINT
    // ignored; fdisim installs its handler whatever it inherits.)
    const std::string script =
        "\"" + std::string(FDISIM_EXE) + "\" run " + file.string() + " --out " + out.string() +
        " -q --allow-large & p=$!; n=0; until ls -d " + out.string() +
        ".partial-* >/dev/null 2>&1 || [ $n -gt 600 ]; do n=$((n+1)); sleep 0.05; done; "
        "sleep 0.5; kill -" +
        signal + " $p; wait $p; echo exit=$?";
    const Result r = fdisim_shell(script);
    INFO(signal << ": " << r.output);
    CHECK(r.output.find("exit=130") != std::string::npos);
    const std::string summary = read(out / "summary.json");
    CHECK(summary.find("\"verdict\": \"interrupted\"") != std::string::npos);
    CHECK(summary.find("\"last_complete_step\"") != std::string::npos);
  }
  for (const auto& e : fs::directory_iterator(scratch.path)) {
    CHECK(e.path().filename().string().find(".partial-") == std::string::npos);
  }
}

SCENARIO("a run estimated above 2 GiB of files is refused unless --allow-large") {
  ScratchDir scratch;
  const fs::path file = scratch.path / "huge.yaml";
  std::ofstream(file) << "base: " << scenario("straight-and-level.yaml")
                      << "\nname: huge\nduration_s: 1000000\n";
  const fs::path out = scratch.path / "run";
  const Result r = run_fdisim("run " + file.string() + " --out " + out.string());
  INFO(r.output);
  CHECK(r.exit_code == 2);
  CHECK(r.output.find("would write about") != std::string::npos);
  CHECK(r.output.find("--allow-large") != std::string::npos);
  // Nothing written: the folder holds the scenario alone.
  CHECK(std::distance(fs::directory_iterator(scratch.path), fs::directory_iterator{}) == 1);
  const Result launched = run_fdisim("launch " + file.string() + " --out " + out.string());
  CHECK(launched.exit_code == 2);
  CHECK(launched.output.find("would write about") != std::string::npos);
}

SCENARIO("the output estimate is an upper-side figure of what a run writes") {
  ScratchDir scratch;
  for (const char* name : {"straight-and-level.yaml", "sensor-faults.yaml", "wind-dryden.yaml",
                           "smac-fdi-paper.yaml"}) {
    const fs::path out = scratch.path / name;
    REQUIRE(run_fdisim("run " + scenario(name) + " --out " + out.string() + " -q").exit_code == 0);
    std::uintmax_t written = 0;
    for (const auto& e : fs::directory_iterator(out)) {
      if (e.path().extension() == ".csv") written += fs::file_size(e.path());
    }
    const auto estimate =
        fdisim::run::estimate_output(fdisim::config::load_scenario(scenario(name))).bytes;
    INFO(name << ": written " << written << " B, estimated " << estimate << " B");
    CHECK(estimate >= written);
    CHECK(estimate <= 4 * written);
  }
}

SCENARIO("every command has --help") {
  for (const char* args : {"--help", "run --help", "bench --help", "plot --help"}) {
    const Result r = run_fdisim(args);
    INFO(args);
    CHECK(r.exit_code == 0);
    CHECK_THAT(r.output, Catch::Contains("Usage"));
  }
}

SCENARIO("fdisim plot draws the standard figures of a run directory") {
  ScratchDir scratch;
  const fs::path short_run = scratch.path / "short.yaml";
  {
    std::ofstream f(short_run);
    f << "name: short\naircraft: " << FDISIM_SOURCE_DIR << "/deploy/aircraft/smac-fdi.yaml\n"
      << "duration_s: 5\nbase_rate_hz: 200\nseed: 1\n"
      << "components:\n  plant: {}\n  sensors: {}\n  autopilot: {}\n  recorder: {}\n"
      << "faults: [{surface: rudder, kind: stuck, angle_deg: 1, start_s: 2}]\n";
  }
  const fs::path out = scratch.path / "run";
  const Result r = run_fdisim("run " + short_run.string() + " -q --plots --out " + out.string());
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  for (const char* png : {"flight.png", "surfaces.png"}) {
    const std::string bytes = read(out / "plots" / png);
    CHECK(bytes.size() > 10000);
    CHECK(bytes.rfind("\x89PNG", 0) == 0);
  }
  WHEN("the directory is not a run") {
    const Result bad = run_fdisim("plot " + scratch.path.string());
    CHECK(bad.exit_code == 2);
    CHECK_THAT(bad.output, Catch::Contains("not a run directory"));
  }
}
