// SPDX-License-Identifier: MIT
#include "app/harness/harness.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

#include "app/run/run_files.h"

namespace fdisim::harness {
namespace {

namespace fs = std::filesystem;

std::int64_t to_ns(double s, const char* what) {
  if (!std::isfinite(s) || s < 0.0 || s > 1e6) {
    throw std::invalid_argument(std::string(what) + ": expected seconds in [0, 1e6], found " +
                                std::to_string(s));
  }
  return std::llround(s * 1e9);
}

Table read_table(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot read");
  Table t;
  std::string line;
  if (!std::getline(in, line)) return t;
  std::stringstream header(line);
  for (std::string cell; std::getline(header, cell, ',');) t.columns.push_back(cell);
  while (std::getline(in, line)) {
    std::vector<double> row;
    row.reserve(t.columns.size());
    const char* p = line.c_str();
    while (*p) {
      char* end = nullptr;
      row.push_back(std::strtod(p, &end));
      p = *end == ',' ? end + 1 : end;
      if (end == p && *p) break;  // not a number: stop this row rather than loop
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

// A private folder for the recorder's files, removed whatever happens.
struct ScratchDir {
  fs::path path;
  ScratchDir() {
    std::string pattern = (fs::temp_directory_path() / "fdisim-harness-XXXXXX").string();
    if (!::mkdtemp(pattern.data()))
      throw std::runtime_error("harness: cannot create a temp folder");
    path = pattern;
  }
  ~ScratchDir() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
};

}  // namespace

std::vector<double> Table::column(const std::string& name) const {
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (columns[c] != name) continue;
    std::vector<double> values;
    values.reserve(rows.size());
    for (const auto& row : rows) values.push_back(c < row.size() ? row[c] : NAN);
    return values;
  }
  std::string known;
  for (const auto& c : columns) known += (known.empty() ? "" : ", ") + c;
  throw std::out_of_range("no column '" + name + "' (columns: " + known + ")");
}

config::Scenario apply(config::Scenario s, const Overrides& o) {
  if (o.seed) s.seed = *o.seed;
  if (o.duration_s) {
    const std::int64_t ns = to_ns(*o.duration_s, "duration_s");
    if (ns < s.dt_ns || ns % s.dt_ns != 0) {
      throw std::invalid_argument("duration_s: expected a whole number of base steps of " +
                                  std::to_string(s.dt_ns) + " ns");
    }
    s.duration_ns = ns;
  }
  for (const Overrides::FaultTimes& f : o.faults) {
    if (f.index >= s.faults.size()) {
      throw std::invalid_argument("faults[" + std::to_string(f.index) + "]: the scenario has " +
                                  std::to_string(s.faults.size()) + " faults");
    }
    config::FaultSpec& spec = s.faults[f.index];
    if (f.start_s) spec.start_ns = to_ns(*f.start_s, "start_s");
    if (f.end_s) spec.end_ns = *f.end_s < 0 ? config::kNever : to_ns(*f.end_s, "end_s");
    if (spec.end_ns <= spec.start_ns) {
      throw std::invalid_argument("faults[" + std::to_string(f.index) +
                                  "]: end_s must be after start_s");
    }
  }
  return s;
}

Result run(const config::Scenario& scenario, const Overrides& overrides) {
  Result result;
  result.scenario = apply(scenario, overrides);
  RunOptions options;
  std::optional<ScratchDir> scratch;
  if (overrides.record) {
    scratch.emplace();
    options.record_dir = scratch->path.string();
  }
  result.run = run_in_process(result.scenario, options);
  result.summary_json = run::summary_json(result.scenario, result.run);
  if (scratch) {
    for (const auto& entry : fs::directory_iterator(scratch->path)) {
      if (entry.path().extension() != ".csv") continue;
      result.signals.emplace(entry.path().stem().string(), read_table(entry.path()));
    }
  }
  return result;
}

Result run_scenario(const std::string& path, const Overrides& overrides) {
  return run(config::load_scenario(path), overrides);
}

}  // namespace fdisim::harness
