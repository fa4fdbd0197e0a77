// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "app/run/simulation.h"
#include "config/scenario.h"

// A test harness for integration tests: runs a scenario in this process, with overrides, and
// hands back the summary and every recorded signal. Deterministic (same inputs, same
// fingerprint and bytes), and fast: the default 300 s scenario takes about 0.2 s.
namespace fdisim::harness {

/// Changes applied to the loaded scenario before the run (the run id follows them).
struct Overrides {
  std::optional<std::uint64_t> seed;
  std::optional<double> duration_s;  ///< whole base steps
  struct FaultTimes {
    std::size_t index = 0;  ///< into the scenario's fault list
    std::optional<double> start_s;
    std::optional<double> end_s;  ///< a negative value: the fault does not end
  };
  std::vector<FaultTimes> faults;
  bool record = true;  ///< false: no CSVs (summary and scores only; faster)
};

/// One recorded CSV: its columns by name, all as doubles.
struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  /// The column `name`; throws std::out_of_range listing the columns when there is none.
  std::vector<double> column(const std::string& name) const;
};

struct Result {
  config::Scenario scenario;  ///< as run, overrides applied
  RunResult run;              ///< fingerprint, flight metrics, FDI scores (typed)
  std::string summary_json;   ///< the text `fdisim run` writes as summary.json
  /// Every CSV of the run by file stem: aircraft_state, sensor_readings, diagnosis_<name>, ...
  std::map<std::string, Table> signals;
};

/// Applies overrides to a scenario. Throws std::invalid_argument (bad index, time outside the
/// run, end before start, duration not a whole number of base steps).
config::Scenario apply(config::Scenario scenario, const Overrides& overrides);

/// Loads, overrides and runs a scenario file. Throws config::ConfigError for a bad file,
/// std::invalid_argument for bad overrides, std::runtime_error when the run fails.
Result run_scenario(const std::string& path, const Overrides& overrides = {});
/// The same for a scenario already loaded.
Result run(const config::Scenario& scenario, const Overrides& overrides = {});

}  // namespace fdisim::harness
