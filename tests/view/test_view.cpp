// SPDX-License-Identifier: MIT
// The live view's reading of run directories (app/view): complete lines only, the names it
// serves, the status of a finished run, the report's decimation.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

#include "app/view/run_report.h"
#include "app/view/run_source.h"
#include "tests/support/temp_dir.h"

using namespace fdisim;

namespace {

void write(const std::filesystem::path& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
}

std::size_t count_lines(const std::string& text) {
  std::size_t n = 0;
  for (const char c : text) n += c == '\n';
  return n;
}

}  // namespace

SCENARIO("the viewer reads only the complete lines of a file being written") {
  CHECK(view::complete_lines("a,b\n1,2\n3,") == "a,b\n1,2\n");
  CHECK(view::complete_lines("3,4") == "");
  CHECK(view::complete_lines("") == "");

  testing::TempDir dir("view");
  write(dir.path / "aircraft_state.csv", "t_s,step,altitude_m\n0,0,100\n0.02,4,100.5\n0.04,8,10");
  view::RunSource source(dir.path.string());
  std::uint64_t next = 0;
  const auto text = source.read("aircraft_state.csv", 0, 1 << 20, &next);
  REQUIRE(text);
  CHECK(*text == "t_s,step,altitude_m\n0,0,100\n0.02,4,100.5\n");
  CHECK(next == text->size());
  // The writer finishes the line: the next read from `next` gets exactly it.
  write(dir.path / "aircraft_state.csv",
        "t_s,step,altitude_m\n0,0,100\n0.02,4,100.5\n0.04,8,101\n");
  const auto rest = source.read("aircraft_state.csv", next, 1 << 20, &next);
  REQUIRE(rest);
  CHECK(*rest == "0.04,8,101\n");
  // A cap cuts at a line end too.
  const auto capped = source.read("aircraft_state.csv", 0, 30, &next);
  REQUIRE(capped);
  CHECK(*capped == "t_s,step,altitude_m\n0,0,100\n");
  CHECK(next == capped->size());
  CHECK_FALSE(source.read("no_such.csv", 0, 100, &next));
  CHECK_FALSE(source.read("../aircraft_state.csv", 0, 100, &next));
}

SCENARIO("the viewer serves run files by plain names only") {
  CHECK(view::servable_name("diagnosis_smac.csv"));
  CHECK(view::servable_name("summary.json"));
  CHECK(view::servable_name("scenario.yaml"));
  CHECK_FALSE(view::servable_name("../etc/passwd.csv"));
  CHECK_FALSE(view::servable_name("a/b.csv"));
  CHECK_FALSE(view::servable_name("report.html"));
  CHECK_FALSE(view::servable_name(".csv"));
  CHECK_FALSE(view::servable_name(""));
}

SCENARIO(
    "a directory without a summary that nobody writes is incomplete; a run's staging "
    "folder is found from its final path") {
  testing::TempDir dir("view");
  const std::filesystem::path final_path = dir.path / "run";
  view::RunSource waiting(final_path.string());
  CHECK(waiting.directory().empty());
  CHECK(waiting.status_json().find("\"state\":\"waiting\"") != std::string::npos);
  // This process is alive: its staging folder is the run's while it is written.
  const std::filesystem::path staging = dir.path / ("run.partial-" + std::to_string(::getpid()));
  std::filesystem::create_directories(staging);
  write(staging / "aircraft_state.csv", "t_s,step,altitude_m\n0,0,100\n0.02,4,100\n");
  CHECK(waiting.directory() == staging.string());
  const std::string status = waiting.status_json();
  CHECK(status.find("\"recorded_step\":4") != std::string::npos);
  CHECK(status.find("\"state\":\"running\"") != std::string::npos);
  std::filesystem::rename(staging, final_path);
  view::RunSource done(final_path.string());
  CHECK(done.status_json().find("\"state\":\"incomplete\"") != std::string::npos);
  write(final_path / "summary.json", R"({"verdict": "ok", "real_time_factor": 12.5})");
  const std::string finished = done.status_json();
  CHECK(finished.find("\"state\":\"finished\"") != std::string::npos);
  CHECK(finished.find("\"rtf_overall\":12.5") != std::string::npos);
}

SCENARIO("the report keeps every n-th row and every edge of a flag") {
  std::ostringstream csv;
  csv << "t_s,step,fault_detected,noise,other\n";
  for (int i = 0; i < 10000; ++i) {
    // One alarm of three rows at 5001..5003, off the stride of 7.
    csv << i * 0.02 << ',' << i * 4 << ',' << ((i >= 5001 && i <= 5003) ? 1 : 0) << ','
        << 0.123456789 * i << ",7\n";
  }
  const std::string out = view::decimate_csv(
      csv.str(), 1500, [](const std::string& c) { return c == "fault_detected" || c == "noise"; });
  std::istringstream in(out);
  std::string header;
  std::getline(in, header);
  CHECK(header == "t_s,step,fault_detected,noise");
  const std::size_t rows = count_lines(out) - 1;
  CHECK(rows >= 1400);
  CHECK(rows <= 1500 + 4);
  // Both edges of the alarm, each with the row before it.
  CHECK(out.find("\n100,20000,0,") != std::string::npos);
  CHECK(out.find("\n100.02,20004,1,") != std::string::npos);
  CHECK(out.find("\n100.06,20012,1,") != std::string::npos);
  CHECK(out.find("\n100.08,20016,0,") != std::string::npos);
  // Numbers to 5 significant digits; the last row is kept.
  CHECK(out.find("\n199.98,39996,0,1234.4\n") != std::string::npos);
}
