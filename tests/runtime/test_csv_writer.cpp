// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "components/record/csv_writer.h"

using fdisim::record::CsvWriter;
using fdisim::record::format_seconds;

SCENARIO("times are written exactly from integer nanoseconds") {
  CHECK(format_seconds(0) == "0");
  CHECK(format_seconds(5'000'000) == "0.005");
  CHECK(format_seconds(300'000'000'000) == "300");
  CHECK(format_seconds(10'005'000'000) == "10.005");
  CHECK(format_seconds(1) == "0.000000001");
}

SCENARIO("a CSV has a header row, time and step first, and exact numbers") {
  const auto path = std::filesystem::temp_directory_path() /
                    ("fdisim-csv-test-" + std::to_string(::getpid()) + ".csv");
  {
    CsvWriter csv(path.string(), {"a", "b"});
    csv.begin_row(20'000'000, 4);
    csv.add(0.1);
    csv.add(static_cast<std::int64_t>(-3));
    csv.end_row();
    csv.close();
  }
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  std::filesystem::remove(path);
  CHECK(text.str() == "t_s,step,a,b\n0.02,4,0.1,-3\n");
}
