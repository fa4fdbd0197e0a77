// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

struct sqlite3;

// The campaign database (SQLite; schema in docs/CAMPAIGNS.md). Each run's rows are written in
// one transaction, so the file holds whole runs only, also after a crash.
namespace fdisim::campaign {

/// One row of `results`: a run's fault scored for one diagnoser.
struct ResultRow {
  int run = 0;
  int fault = 0;  ///< index in the run's fault list
  std::string diagnoser;
  std::string kind;
  std::string fault_class;
  std::string fault_kind;
  std::string target;
  double magnitude = 0.0;  ///< in the class's file units
  double start_s = 0.0;
  std::optional<double> end_s;
  bool can_isolate = false;  ///< target is one of the diagnoser's target_names
  bool detected = false;
  /// Detected at the scheme's first step at or after the fault's start: its alarm was (in
  /// all likelihood) already up when the fault began.
  bool alarm_at_start = false;
  std::optional<double> detection_delay_s;
  std::optional<double> isolation_delay_s;
  std::string isolated_as;
  bool isolation_correct = false;
  std::optional<double> removal_delay_s;
  std::optional<double> correct_isolation_delay_s;
  double correct_isolation_share = 0.0;  ///< of the fault's active steps (README "Scoring")
  double longest_ambiguity_s = 0.0;
};

struct FalseAlarmRow {
  int run = 0;
  std::string diagnoser;
  int count = 0;
  double fault_free_s = 0.0;  ///< fault-free flight time the count is over
  double alarm_s = 0.0;       ///< of that time, in alarm (a latched alarm counts once above)
};

/// One row of `tracking`: how a run held its pitch (components/record/pitch_tracking.h), for
/// the loop that flew the elevators: "mrac", or "autopilot" (the run's plain-autopilot twin,
/// campaign key autopilot_twin).
struct TrackingRow {
  int run = 0;
  std::string controller;
  double from_s = 0.0;  ///< rms and peak count from here (the first failure; 0 without one)
  double rms_rad = 0.0;
  double peak_rad = 0.0;
  std::optional<double> settled_rad;  ///< max |e| from 5 s after each failure; none: no failure
  bool lost = false;                  ///< loss of control: |e| >= 0.1 rad at some time
  std::optional<double> lost_s;
};

struct RunRow {
  int index = 0;
  std::uint64_t seed = 0;  ///< the run's scenario seed
  std::string fault_class;
  std::string status;        ///< "ok" or "failed"
  std::string error;         ///< failed: the exception's message
  double wall_time_s = 0.0;  ///< timing: not reproducible
  std::string scenario_yaml;
  std::string fingerprint;  ///< 16 hex digits; empty when failed
};

struct StepCostRow {
  std::string diagnoser;
  std::string kind;
  std::int64_t total_ns = 0;
  std::int64_t steps = 0;
};

struct CampaignRow {
  std::string name;
  std::string file_hash;
  std::string base_scenario;
  int runs = 0;
  std::uint64_t seed = 0;
  /// The campaign file as given and its text (table `campaign_file`): `fdisim report` reads the
  /// cells, criteria and purpose from it. Empty in a database written before it was kept.
  std::string file_path;
  std::string file_text;
};

/// A SQLite error with the database's message and what was being done.
class DbError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Database {
 public:
  /// Opens (creating if needed) the file and makes the schema. Throws DbError.
  explicit Database(const std::string& path);
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  /// The campaign row; absent in a new database.
  std::optional<CampaignRow> campaign() const;
  /// Writes the campaign row of a new database; an existing one must have the same name and
  /// file hash (else DbError: the database belongs to another campaign or another version).
  void bind_campaign(const CampaignRow& row);

  /// Indices of the runs recorded (ok or failed).
  std::set<int> recorded_runs() const;
  /// One run with its results, false alarms and step costs, in one transaction.
  void write_run(const RunRow& run, const std::vector<ResultRow>& results,
                 const std::vector<FalseAlarmRow>& false_alarms,
                 const std::vector<StepCostRow>& costs = {},
                 const std::vector<TrackingRow>& tracking = {});

  std::vector<RunRow> runs() const;
  std::vector<ResultRow> results() const;           ///< ordered by run, fault, diagnoser
  std::vector<FalseAlarmRow> false_alarms() const;  ///< ordered by run, diagnoser
  std::vector<TrackingRow> tracking() const;        ///< ordered by run, controller
  /// Totals per diagnoser over every run (the `step_cost` view).
  std::vector<StepCostRow> step_costs() const;
  std::vector<StepCostRow> run_step_costs(int run) const;

  /// Unions a part (a shard of the same campaign) into this database, one transaction per
  /// run. A run present in both must have the same status and fingerprint, else DbError; it is
  /// kept once (merging a part twice changes nothing).
  void merge_from(const std::string& part_path);

  /// Runs a statement that returns nothing (throws DbError).
  void exec(const std::string& sql) const;

 private:
  void require_current_results_table() const;

  sqlite3* db_ = nullptr;
  std::string path_;
};

}  // namespace fdisim::campaign
