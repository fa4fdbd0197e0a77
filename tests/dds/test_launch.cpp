// SPDX-License-Identifier: MIT
// Launched runs: one process per component over Fast DDS (localhost profile), each test on its
// own domain. Every child is killed by the fixture even when a check fails.
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <unistd.h>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <nlohmann/json.hpp>

#include "dds/launch/shm_cleanup.h"
#include "process_fixture.h"

using namespace fdisim::testing;
namespace fs = std::filesystem;

namespace {

const std::string kShort = source_path("tests/dds/short-straight-and-level.yaml");
const std::string kShortStuck = source_path("tests/dds/short-stuck-elevator.yaml");
const std::string kLong = source_path("deploy/scenarios/straight-and-level.yaml");
const std::string kSensorsWind = source_path("tests/dds/short-sensor-faults-wind.yaml");

nlohmann::json summary(const std::string& dir) {
  std::ifstream in(dir + "/summary.json");
  REQUIRE(in);
  return nlohmann::json::parse(in);
}

nlohmann::json in_process_summary(const std::string& scenario, const std::string& dir) {
  Process run({fdisim_exe(), "run", scenario, "--out", dir + "/run", "-q"}, dir + "/run.log");
  REQUIRE(run.wait(60) == 0);
  return summary(dir + "/run");
}

std::string in_process_fingerprint(const std::string& scenario, const std::string& dir) {
  return in_process_summary(scenario, dir)["fingerprint"];
}

// A launched run's summary holds what fdisim run's does (wall time and mode aside).
void check_same_summary(const nlohmann::json& launched, const nlohmann::json& in_process) {
  for (const char* key :
       {"scenario", "steps", "sim_time_s", "fingerprint", "trim", "flight", "diagnosis"}) {
    INFO(key);
    CHECK(launched.contains(key) == in_process.contains(key));
    if (in_process.contains(key)) CHECK(launched[key] == in_process[key]);
  }
}

std::vector<std::string> launch_args(const std::string& scenario, const std::string& out,
                                     int domain, std::vector<std::string> extra = {}) {
  std::vector<std::string> a{fdisim_exe(),          "launch", scenario, "--out", out, "--domain",
                             std::to_string(domain)};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

void check_clean(int domain, const std::set<std::string>& shm_before) {
  CHECK(processes_with_arg("--domain", std::to_string(domain)).empty());
  CHECK(stale_shm(shm_before).empty());
}

std::size_t csv_rows(const std::string& path) {
  std::ifstream in(path);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

// Waits until the coordinator has admitted every member of the default's short/long scenario
// (it grants the first window right after): a member stopped or killed before that would
// test admission, not the running protocol (seen: UDP discovery took > 3 s under load).
bool wait_until_admitted(Process& launch) {
  for (const char* member : {"autopilot", "plant", "recorder", "sensors"}) {
    if (!wait_for_log(launch, std::string(member) + " ready", 30)) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("fdisim launch gives the fingerprint of fdisim run, across repeats and with pacing") {
  const auto shm = fdisim::launch::fastdds_shm_files();
  const std::string dir = scratch_dir("fingerprints");
  const int domain = claim_test_domain();
  for (const std::string& scenario : {kShort, kShortStuck}) {
    const nlohmann::json reference = in_process_summary(scenario, dir);
    const std::string expected = reference["fingerprint"];
    REQUIRE(reference.contains("flight"));
    for (int repeat = 0; repeat < 2; ++repeat) {
      const std::string out = dir + "/launch" + std::to_string(repeat);
      std::vector<std::string> extra{"-q", "--force"};
      if (repeat == 1) extra.insert(extra.end(), {"--speed", "40", "--window", "16"});
      Process launch(launch_args(scenario, out, domain, extra), dir + "/launch.log");
      INFO(scenario << " repeat " << repeat);
      REQUIRE(launch.wait(60) == 0);
      const auto s = summary(out);
      CHECK(s["verdict"] == "ok");
      CHECK(s["fingerprint"] == expected);
      check_same_summary(s, reference);
      CHECK_FALSE(fs::exists(out + "/recorder-summary.json"));
      for (const char* csv : {"aircraft_state", "actuator_commands", "sensor_readings"}) {
        CHECK(csv_rows(out + "/" + csv + ".csv") == csv_rows(dir + "/run/" + csv + ".csv"));
      }
      check_clean(domain, shm);
    }
    fs::remove_all(dir + "/run");
  }
}

// Every topic a diagnoser consumes (sensor_readings, redundant_sensor_readings,
// actuator_commands, surface_deflections) and the plant's wind and fault paths, launched.
// No diagnoser kind is built in on this branch yet (the members are the fdisim binary, so the
// toy kinds of tests/runtime cannot be used): add a diagnoser case here once smac_fdi lands.
TEST_CASE(
    "fdisim launch with sensor faults, redundant sensors and wind gives fdisim run's result") {
  const auto shm = fdisim::launch::fastdds_shm_files();
  const std::string dir = scratch_dir("sensors-wind");
  const int domain = claim_test_domain();
  const nlohmann::json reference = in_process_summary(kSensorsWind, dir);
  const std::string out = dir + "/launch";
  Process launch(launch_args(kSensorsWind, out, domain, {"-q", "--force"}), dir + "/launch.log");
  INFO(launch.log());
  REQUIRE(launch.wait(60) == 0);
  const auto s = summary(out);
  CHECK(s["verdict"] == "ok");
  check_same_summary(s, reference);
  for (const char* csv :
       {"aircraft_state", "sensor_readings", "redundant_sensor_readings", "surface_deflections"}) {
    INFO(csv);
    CHECK(csv_rows(out + "/" + csv + ".csv") == csv_rows(dir + "/run/" + csv + ".csv"));
  }
  check_clean(domain, shm);
}

TEST_CASE("a SIGKILLed component ends the launched run with its name and step") {
  const auto shm = fdisim::launch::fastdds_shm_files();
  const std::string dir = scratch_dir("sigkill");
  const int domain = claim_test_domain();
  const double stall = 3.0;
  Process launch(launch_args(kLong, dir + "/out", domain, {"--stall-timeout", "3"}), dir + "/log");
  REQUIRE(wait_until_admitted(launch));
  const pid_t plant = member_pid("plant", domain);
  REQUIRE(plant > 0);
  ::usleep(700'000);  // let the run get going
  ::kill(plant, SIGKILL);
  const int code = launch.wait(stall + 1.0);
  INFO(launch.log());
  REQUIRE(code != -1);  // exited within the stall timeout plus a second
  CHECK(code != 0);
  CHECK(launch.log().find("component 'plant' crashed") != std::string::npos);
  const auto s = summary(dir + "/out");
  CHECK(s["verdict"] == "failed");
  CHECK(s["failed_component"] == "plant");
  const std::int64_t last = s["last_complete_step"];
  CHECK(last > 0);
  CHECK(s["failed_step"].get<std::int64_t>() > last - 1);
  // Recorded up to the last complete step (the recorder records every 4th step).
  CHECK(csv_rows(dir + "/out/aircraft_state.csv") >= static_cast<std::size_t>(last / 4));
  check_clean(domain, shm);
}

namespace {

// Stops (SIGSTOP) or kills (SIGKILL) the coordinator of a long launched run: the launch ends
// within the stall timeout plus a second, failed, and keeps the run directory with the verdict,
// the coordinator named and the last complete step it announced (issue 24).
void check_coordinator_loss_kept(int signal, const std::string& named) {
  const auto shm = fdisim::launch::fastdds_shm_files();
  const std::string dir = scratch_dir("coordinator-" + std::to_string(signal));
  const int domain = claim_test_domain();
  const double stall = 2.0;
  Process launch(launch_args(kLong, dir + "/out", domain, {"--stall-timeout", "2"}), dir + "/log");
  REQUIRE(wait_until_admitted(launch));
  const pid_t coordinator = coordinator_pid(domain);
  REQUIRE(coordinator > 0);
  ::usleep(700'000);
  ::kill(coordinator, signal);
  const int code = launch.wait(stall + 1.0);
  INFO(launch.log());
  REQUIRE(code != -1);
  CHECK(code == 1);
  CHECK(launch.log().find(named) != std::string::npos);
  const auto s = summary(dir + "/out");
  CHECK(s["verdict"] == "failed");
  CHECK(s["failed_component"] == "coordinator");
  CHECK(s["last_complete_step"].get<std::int64_t>() > 0);
  CHECK(s["error"].get<std::string>().find(named) != std::string::npos);
  CHECK(fs::exists(dir + "/out/scenario.yaml"));
  CHECK(csv_rows(dir + "/out/aircraft_state.csv") > 1);
  check_clean(domain, shm);
}

}  // namespace

TEST_CASE("a stopped (SIGSTOP) coordinator ends the launch, which keeps the run directory") {
  check_coordinator_loss_kept(SIGSTOP, "the coordinator stalled");
}

TEST_CASE("a SIGKILLed coordinator ends the launch, which keeps the run directory") {
  check_coordinator_loss_kept(SIGKILL, "killed by signal 9");
}

TEST_CASE("a member started by hand leaves when its coordinator stops granting") {
  // The launch waits long (30 s); the member's own watch (--stall-timeout 2) must end it first:
  // the coordinator repeats its latest grant while it runs, and a stopped one sends none.
  const std::string dir = scratch_dir("member-watch");
  const int domain = claim_test_domain();
  Process launch(
      launch_args(kLong, dir + "/out", domain, {"--external", "sensors", "--stall-timeout", "30"}),
      dir + "/log");
  REQUIRE(wait_for_log(launch, "sensors is external", 30));
  Process sensors({fdisim_exe(), "component", "sensors", kLong, "--domain", std::to_string(domain),
                   "--stall-timeout", "2"},
                  dir + "/sensors.log");
  REQUIRE(wait_until_admitted(launch));
  ::usleep(700'000);
  const pid_t coordinator = coordinator_pid(domain);
  REQUIRE(coordinator > 0);
  ::kill(coordinator, SIGSTOP);
  const int code = sensors.wait(2.0 + 1.5);
  INFO(sensors.log());
  CHECK(code == 1);
  CHECK(sensors.log().find("the coordinator is lost: no grant for 2.0 s") != std::string::npos);
  ::kill(coordinator, SIGCONT);  // the fixtures kill the rest
}

namespace {

// Stops the sensors member of a long launched run with SIGSTOP and checks that the run ends
// within `wait_s`, failed, naming sensors as stalled.
void check_stopped_sensors_named(const std::string& transport, int domain, double wait_s) {
  const auto shm = fdisim::launch::fastdds_shm_files();
  const std::string dir = scratch_dir("sigstop-" + transport);
  Process launch(
      launch_args(kLong, dir + "/out", domain, {"--stall-timeout", "2", "--transport", transport}),
      dir + "/log");
  REQUIRE(wait_until_admitted(launch));
  const pid_t sensors = member_pid("sensors", domain);
  REQUIRE(sensors > 0);
  ::usleep(700'000);
  ::kill(sensors, SIGSTOP);
  const int code = launch.wait(wait_s);
  INFO(launch.log());
  REQUIRE(code != -1);
  CHECK(code != 0);
  CHECK(launch.log().find("component 'sensors' stalled") != std::string::npos);
  const auto s = summary(dir + "/out");
  CHECK(s["verdict"] == "failed");
  CHECK(s["failed_component"] == "sensors");
  check_clean(domain, shm);
}

}  // namespace

TEST_CASE("a stopped (SIGSTOP) component makes the stall timeout fire") {
  // Over UDP nothing but the stall timeout (2 s) can end the run.
  check_stopped_sensors_named("udp", claim_test_domain(), 2.0 + 1.0 + 0.5);
}

TEST_CASE("a stopped component over shared memory is named, not the peer it blocks") {
  // A member stopped inside a write holds a Fast DDS interprocess mutex; its reader may abort
  // after the mutex timeout before the stall timeout fires. Either way the stopped one is the
  // cause, and the coordinator checks for stopped members before it blames a dead or silent one.
  check_stopped_sensors_named("shm", claim_test_domain(), 2.0 + 15.0);
}

TEST_CASE("a component started by hand joins a launched run that waits for it") {
  const auto shm = fdisim::launch::fastdds_shm_files();
  const std::string dir = scratch_dir("external");
  const int domain = claim_test_domain();
  const std::string expected = in_process_fingerprint(kShort, dir);
  Process launch(launch_args(kShort, dir + "/out", domain, {"--external", "sensors"}),
                 dir + "/log");
  REQUIRE(wait_for_log(launch, "sensors is external", 30));
  ::usleep(500'000);  // the others are up and waiting (not needed, but the realistic order)
  Process sensors({std::string(FDISIM_BINARY_DIR) + "/bin/fdisim-sensors", kShort, "--domain",
                   std::to_string(domain)},
                  dir + "/sensors.log");
  INFO(launch.log());
  REQUIRE(launch.wait(60) == 0);
  CHECK(sensors.wait(10) == 0);
  CHECK(summary(dir + "/out")["fingerprint"] == expected);
  check_clean(domain, shm);
}

TEST_CASE("a member with another resolved scenario is refused by name, at the key that differs") {
  const auto shm = fdisim::launch::fastdds_shm_files();
  const std::string dir = scratch_dir("foreign-scenario");
  const int domain = claim_test_domain();
  // The same scenario on "another host": one value differs (the aircraft path made absolute).
  std::ifstream in(kShort);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto replace = [&](const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    REQUIRE(at != std::string::npos);
    text.replace(at, from.size(), to);
  };
  replace("../../deploy/", source_path("deploy/"));
  replace("sensors: {noise: true}", "sensors: {noise: false}");
  const std::string other = dir + "/other.yaml";
  std::ofstream(other) << text;
  Process launch(launch_args(kShort, dir + "/out", domain, {"--external", "sensors"}),
                 dir + "/log");
  REQUIRE(wait_for_log(launch, "sensors is external", 30));
  Process sensors({fdisim_exe(), "component", "sensors", other, "--domain", std::to_string(domain)},
                  dir + "/sensors.log");
  const int code = launch.wait(60);
  INFO(launch.log());
  INFO(sensors.log());
  CHECK(code == 1);
  CHECK(launch.log().find("component 'sensors' has another resolved scenario (run id ") !=
        std::string::npos);
  CHECK(launch.log().find("first differing key components.sensors.noise (here false, the run's "
                          "true): refused") != std::string::npos);
  CHECK(sensors.wait(20) == 1);
  check_clean(domain, shm);
}

TEST_CASE("a member that never joins ends the launch with a clear message") {
  const auto shm = fdisim::launch::fastdds_shm_files();
  const std::string dir = scratch_dir("join-timeout");
  const int domain = claim_test_domain();
  Process launch(
      launch_args(kShort, dir + "/out", domain, {"--external", "autopilot", "--join-timeout", "2"}),
      dir + "/log");
  const int code = launch.wait(30);
  INFO(launch.log());
  CHECK(code == 3);
  CHECK(launch.log().find("member(s) autopilot did not join within 2.0 s") != std::string::npos);
  check_clean(domain, shm);
}

TEST_CASE("Ctrl-C stops every process, flushes the files and says interrupted") {
  const auto shm = fdisim::launch::fastdds_shm_files();
  const std::string dir = scratch_dir("sigint");
  const int domain = claim_test_domain();
  Process launch(launch_args(kLong, dir + "/out", domain), dir + "/log");
  REQUIRE(wait_until_admitted(launch));
  ::usleep(700'000);
  ::kill(launch.pid(), SIGINT);
  const int code = launch.wait(10);
  INFO(launch.log());
  CHECK(code == 130);
  const auto s = summary(dir + "/out");
  CHECK(s["verdict"] == "interrupted");
  CHECK(csv_rows(dir + "/out/aircraft_state.csv") > 10);
  check_clean(domain, shm);
}

TEST_CASE("a run joins in a domain where a dead run left its shared-memory ports") {
  // Port segments that a dead run left without their lock and mutex files (captured in
  // tests/dds/data) keep that run's state: a new participant that opens one (same domain, same
  // participant id) was reached by nobody, and every later run in the domain timed out joining
  // (checked by hand against a build without the fix: exit 3, "plant did not join"). The
  // participants now remove their domain's unused ports before they start.
  const auto shm = fdisim::launch::fastdds_shm_files();
  const std::string dir = scratch_dir("dead-ports");
  const int domain = claim_test_domain();
  std::vector<std::string> planted;
  for (int id = 1; id <= 3; ++id) {
    const std::string port = std::to_string(7400 + 250 * domain + 10 + 2 * id);
    const std::string to = "/dev/shm/fastrtps_port" + port;
    REQUIRE_FALSE(fs::exists(to));
    const std::string unzip = "gzip -dc '" + source_path("tests/dds/data/dead-port-id") +
                              std::to_string(id) + ".bin.gz' > " + to;
    REQUIRE(std::system(unzip.c_str()) == 0);
    planted.push_back(to);
  }
  Process run(launch_args(kShort, dir + "/out", domain,
                          {"-q", "--transport", "shm", "--join-timeout", "15"}),
              dir + "/log");
  const int code = run.wait(60);
  INFO(run.log());
  CHECK(code == 0);
  for (const auto& f : planted) {
    std::error_code ec;
    fs::remove(f, ec);  // still there only if the participants did not remove them
  }
  check_clean(domain, shm);
}

TEST_CASE("the sweep removes only unused port files of its own domain") {
  const int domain = claim_test_domain();
  const int other_domain = claim_test_domain();
  auto port_file = [](int d, int offset) {
    return "/dev/shm/fastrtps_port" + std::to_string(7400 + 250 * d + offset);
  };
  const std::string unused = port_file(domain, 230);
  const std::string held = port_file(domain, 232);
  const std::string other = port_file(other_domain, 230);
  for (const auto& f : {unused, held, other}) std::ofstream(f) << "x";
  const int fd = ::open(held.c_str(), O_RDONLY);
  REQUIRE(fd >= 0);
  CHECK(fdisim::launch::remove_stale_domain_ports(domain) >= 1);
  CHECK_FALSE(fs::exists(unused));
  CHECK(fs::exists(held));
  CHECK(fs::exists(other));
  ::close(fd);
  for (const auto& f : {held, other}) fs::remove(f);
}

TEST_CASE("port files of a domain are told apart from other Fast DDS files") {
  using fdisim::launch::is_port_file_of_domain;
  // Domain 208: ports 7400 + 250 * 208 = 59400 .. 59649.
  CHECK(is_port_file_of_domain("fastrtps_port59400", 208));
  CHECK(is_port_file_of_domain("fastrtps_port59411_el", 208));
  CHECK(is_port_file_of_domain("sem.fastrtps_port59649_mutex", 208));
  CHECK_FALSE(is_port_file_of_domain("fastrtps_port59650", 208));
  CHECK_FALSE(is_port_file_of_domain("fastrtps_port59399", 208));
  CHECK_FALSE(is_port_file_of_domain("fastrtps_port59410", 207));
  CHECK_FALSE(is_port_file_of_domain("fastrtps_port59410_mutex", 208));
  CHECK_FALSE(is_port_file_of_domain("sem.fastrtps_port59410", 208));
  CHECK_FALSE(is_port_file_of_domain("fastrtps_3ab2fca73c05e861", 208));
  CHECK_FALSE(is_port_file_of_domain("fast_datasharing_01.0f_0.0.3.4", 208));
  CHECK_FALSE(is_port_file_of_domain("fastrtps_port", 208));
}
