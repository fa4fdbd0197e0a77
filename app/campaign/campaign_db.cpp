// SPDX-License-Identifier: MIT
#include "app/campaign/campaign_db.h"

#include <sqlite3.h>

#include <stdexcept>

namespace fdisim::campaign {
namespace {

constexpr const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS campaign (
  name TEXT NOT NULL, file_hash TEXT NOT NULL, base_scenario TEXT NOT NULL,
  runs INTEGER NOT NULL, seed TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS runs (
  idx INTEGER PRIMARY KEY, seed TEXT NOT NULL, fault_class TEXT NOT NULL,
  status TEXT NOT NULL CHECK (status IN ('ok', 'failed')), error TEXT NOT NULL,
  wall_time_s REAL NOT NULL, scenario_yaml TEXT NOT NULL, fingerprint TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS results (
  run INTEGER NOT NULL REFERENCES runs(idx), fault INTEGER NOT NULL, diagnoser TEXT NOT NULL,
  kind TEXT NOT NULL, fault_class TEXT NOT NULL, fault_kind TEXT NOT NULL, target TEXT NOT NULL,
  magnitude REAL NOT NULL, start_s REAL NOT NULL, end_s REAL, can_isolate INTEGER NOT NULL,
  detected INTEGER NOT NULL, alarm_at_start INTEGER NOT NULL, detection_delay_s REAL, isolation_delay_s REAL,
  isolated_as TEXT NOT NULL, isolation_correct INTEGER NOT NULL, removal_delay_s REAL,
  correct_isolation_delay_s REAL, correct_isolation_share REAL NOT NULL,
  longest_ambiguity_s REAL NOT NULL,
  PRIMARY KEY (run, fault, diagnoser));
CREATE TABLE IF NOT EXISTS false_alarms (
  run INTEGER NOT NULL REFERENCES runs(idx), diagnoser TEXT NOT NULL, count INTEGER NOT NULL,
  fault_free_s REAL NOT NULL, alarm_s REAL NOT NULL, PRIMARY KEY (run, diagnoser));
CREATE TABLE IF NOT EXISTS run_step_cost (
  run INTEGER NOT NULL REFERENCES runs(idx), diagnoser TEXT NOT NULL, kind TEXT NOT NULL,
  total_ns INTEGER NOT NULL, steps INTEGER NOT NULL, PRIMARY KEY (run, diagnoser));
CREATE TABLE IF NOT EXISTS tracking (
  run INTEGER NOT NULL REFERENCES runs(idx), controller TEXT NOT NULL, from_s REAL NOT NULL,
  rms_rad REAL NOT NULL, peak_rad REAL NOT NULL, settled_rad REAL, lost INTEGER NOT NULL,
  lost_s REAL, PRIMARY KEY (run, controller));
CREATE TABLE IF NOT EXISTS campaign_file (path TEXT NOT NULL, text TEXT NOT NULL);
CREATE VIEW IF NOT EXISTS step_cost AS
  SELECT diagnoser, kind, SUM(total_ns) AS total_ns, SUM(steps) AS steps,
         CAST(SUM(total_ns) AS REAL) / MAX(SUM(steps), 1) AS ns_per_step
  FROM run_step_cost GROUP BY diagnoser, kind;
)sql";

// One prepared statement, finalised on scope exit.
class Statement {
 public:
  Statement(sqlite3* db, const std::string& sql) : db_(db) {
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt_, nullptr) != SQLITE_OK) {
      throw DbError(std::string("sqlite: ") + sqlite3_errmsg(db) + " in: " + sql);
    }
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& bind(int i, const std::string& v) {
    check(sqlite3_bind_text(stmt_, i, v.c_str(), static_cast<int>(v.size()), SQLITE_TRANSIENT));
    return *this;
  }
  Statement& bind(int i, std::int64_t v) {
    check(sqlite3_bind_int64(stmt_, i, v));
    return *this;
  }
  Statement& bind(int i, int v) { return bind(i, static_cast<std::int64_t>(v)); }
  Statement& bind(int i, bool v) { return bind(i, static_cast<std::int64_t>(v ? 1 : 0)); }
  Statement& bind(int i, double v) {
    check(sqlite3_bind_double(stmt_, i, v));
    return *this;
  }
  Statement& bind(int i, const std::optional<double>& v) {
    if (v) return bind(i, *v);
    check(sqlite3_bind_null(stmt_, i));
    return *this;
  }
  /// True while a row is available.
  bool step() {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    throw DbError(std::string("sqlite: ") + sqlite3_errmsg(db_));
  }
  void run() {
    while (step()) {
    }
    sqlite3_reset(stmt_);
    sqlite3_clear_bindings(stmt_);
  }
  std::string text(int c) const {
    const unsigned char* p = sqlite3_column_text(stmt_, c);
    return p ? reinterpret_cast<const char*>(p) : "";
  }
  std::int64_t integer(int c) const { return sqlite3_column_int64(stmt_, c); }
  double real(int c) const { return sqlite3_column_double(stmt_, c); }
  std::optional<double> optional_real(int c) const {
    if (sqlite3_column_type(stmt_, c) == SQLITE_NULL) return std::nullopt;
    return real(c);
  }

 private:
  void check(int rc) const {
    if (rc != SQLITE_OK) throw DbError(std::string("sqlite: ") + sqlite3_errmsg(db_));
  }
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
};

// BEGIN IMMEDIATE .. COMMIT, rolled back when an exception leaves the scope.
class Transaction {
 public:
  explicit Transaction(const Database& db) : db_(db) { db_.exec("BEGIN IMMEDIATE"); }
  ~Transaction() {
    if (!committed_) {
      try {
        db_.exec("ROLLBACK");
      } catch (...) {
      }
    }
  }
  void commit() {
    db_.exec("COMMIT");
    committed_ = true;
  }

 private:
  const Database& db_;
  bool committed_ = false;
};

void insert_campaign_file(sqlite3* db, const CampaignRow& row) {
  Statement s(db, "INSERT INTO campaign_file VALUES (?1, ?2)");
  s.bind(1, row.file_path).bind(2, row.file_text);
  s.run();
}

void insert_results(sqlite3* db, const std::vector<ResultRow>& results) {
  Statement s(db,
              "INSERT INTO results VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, "
              "?14, ?15, ?16, ?17, ?18, ?19, ?20, ?21)");
  for (const ResultRow& r : results) {
    s.bind(1, r.run).bind(2, r.fault).bind(3, r.diagnoser).bind(4, r.kind).bind(5, r.fault_class);
    s.bind(6, r.fault_kind)
        .bind(7, r.target)
        .bind(8, r.magnitude)
        .bind(9, r.start_s)
        .bind(10, r.end_s);
    s.bind(11, r.can_isolate).bind(12, r.detected).bind(13, r.alarm_at_start);
    s.bind(14, r.detection_delay_s).bind(15, r.isolation_delay_s).bind(16, r.isolated_as);
    s.bind(17, r.isolation_correct)
        .bind(18, r.removal_delay_s)
        .bind(19, r.correct_isolation_delay_s);
    s.bind(20, r.correct_isolation_share).bind(21, r.longest_ambiguity_s);
    s.run();
  }
}

}  // namespace

Database::Database(const std::string& path) : path_(path) {
  if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) !=
      SQLITE_OK) {
    const std::string message = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    throw DbError(path + ": cannot open: " + message);
  }
  sqlite3_busy_timeout(db_, 10000);
  try {
    // WAL with synchronous NORMAL: a crash (of the program or the machine) mid-transaction
    // leaves the last committed state; a power cut may lose the last commits, never corrupt.
    // One fsync per checkpoint rather than per run.
    exec("PRAGMA journal_mode = WAL");
    exec("PRAGMA synchronous = NORMAL");
    exec("PRAGMA foreign_keys = ON");
    exec(kSchema);
    require_current_results_table();
  } catch (const DbError& e) {
    sqlite3_close(db_);
    throw DbError(path + ": " + e.what());
  }
}

Database::~Database() { sqlite3_close(db_); }

// CREATE TABLE IF NOT EXISTS keeps an older table as it was: resuming into it would mix rows
// scored with and without the newer columns, so such a database is refused.
void Database::require_current_results_table() const {
  Statement s(db_, "SELECT name FROM pragma_table_info('results')");
  std::set<std::string> columns;
  while (s.step()) columns.insert(s.text(0));
  for (const char* column :
       {"correct_isolation_delay_s", "correct_isolation_share", "longest_ambiguity_s"}) {
    if (!columns.count(column)) {
      throw DbError(std::string("written by an older fdisim (its results table has no column ") +
                    column + "): run the campaign into a new database");
    }
  }
}

void Database::exec(const std::string& sql) const {
  char* error = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &error) != SQLITE_OK) {
    const std::string message = error ? error : sqlite3_errmsg(db_);
    sqlite3_free(error);
    throw DbError("sqlite: " + message);
  }
}

std::optional<CampaignRow> Database::campaign() const {
  Statement s(db_, "SELECT name, file_hash, base_scenario, runs, seed FROM campaign");
  if (!s.step()) return std::nullopt;
  CampaignRow row;
  row.name = s.text(0);
  row.file_hash = s.text(1);
  row.base_scenario = s.text(2);
  row.runs = static_cast<int>(s.integer(3));
  row.seed = std::stoull(s.text(4));
  Statement f(db_, "SELECT path, text FROM campaign_file");
  if (f.step()) {
    row.file_path = f.text(0);
    row.file_text = f.text(1);
  }
  return row;
}

void Database::bind_campaign(const CampaignRow& row) {
  if (const std::optional<CampaignRow> have = campaign()) {
    if (have->name != row.name || have->file_hash != row.file_hash) {
      throw DbError(path_ + ": holds campaign '" + have->name + "' (file hash " + have->file_hash +
                    "), not '" + row.name + "' (file hash " + row.file_hash +
                    "): use another --db, or delete it to start over");
    }
    // A database written before the file's text was kept gets it now (same hash: same text).
    if (have->file_text.empty() && !row.file_text.empty()) {
      Transaction t(*this);
      insert_campaign_file(db_, row);
      t.commit();
    }
    return;
  }
  Transaction t(*this);
  Statement s(db_, "INSERT INTO campaign VALUES (?1, ?2, ?3, ?4, ?5)");
  s.bind(1, row.name).bind(2, row.file_hash).bind(3, row.base_scenario).bind(4, row.runs);
  s.bind(5, std::to_string(row.seed));
  s.run();
  if (!row.file_text.empty()) insert_campaign_file(db_, row);
  t.commit();
}

std::set<int> Database::recorded_runs() const {
  std::set<int> done;
  Statement s(db_, "SELECT idx FROM runs");
  while (s.step()) done.insert(static_cast<int>(s.integer(0)));
  return done;
}

void Database::write_run(const RunRow& run, const std::vector<ResultRow>& results,
                         const std::vector<FalseAlarmRow>& false_alarms,
                         const std::vector<StepCostRow>& costs,
                         const std::vector<TrackingRow>& tracking) {
  Transaction t(*this);
  {
    Statement s(db_, "INSERT INTO runs VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)");
    s.bind(1, run.index).bind(2, std::to_string(run.seed)).bind(3, run.fault_class);
    s.bind(4, run.status).bind(5, run.error).bind(6, run.wall_time_s).bind(7, run.scenario_yaml);
    s.bind(8, run.fingerprint);
    s.run();
  }
  insert_results(db_, results);
  {
    Statement s(db_, "INSERT INTO false_alarms VALUES (?1, ?2, ?3, ?4, ?5)");
    for (const FalseAlarmRow& f : false_alarms) {
      s.bind(1, f.run)
          .bind(2, f.diagnoser)
          .bind(3, f.count)
          .bind(4, f.fault_free_s)
          .bind(5, f.alarm_s);
      s.run();
    }
  }
  {
    Statement s(db_, "INSERT INTO run_step_cost VALUES (?1, ?2, ?3, ?4, ?5)");
    for (const StepCostRow& c : costs) {
      s.bind(1, run.index)
          .bind(2, c.diagnoser)
          .bind(3, c.kind)
          .bind(4, c.total_ns)
          .bind(5, c.steps);
      s.run();
    }
  }
  {
    Statement s(db_, "INSERT INTO tracking VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)");
    for (const TrackingRow& r : tracking) {
      s.bind(1, run.index).bind(2, r.controller).bind(3, r.from_s).bind(4, r.rms_rad);
      s.bind(5, r.peak_rad).bind(6, r.settled_rad).bind(7, r.lost).bind(8, r.lost_s);
      s.run();
    }
  }
  t.commit();
}

std::vector<RunRow> Database::runs() const {
  std::vector<RunRow> rows;
  Statement s(
      db_,
      "SELECT idx, seed, fault_class, status, error, wall_time_s, scenario_yaml, fingerprint "
      "FROM runs ORDER BY idx");
  while (s.step()) {
    rows.push_back({static_cast<int>(s.integer(0)), std::stoull(s.text(1)), s.text(2), s.text(3),
                    s.text(4), s.real(5), s.text(6), s.text(7)});
  }
  return rows;
}

std::vector<ResultRow> Database::results() const {
  std::vector<ResultRow> rows;
  Statement s(db_, "SELECT * FROM results ORDER BY run, fault, diagnoser");
  while (s.step()) {
    ResultRow r;
    r.run = static_cast<int>(s.integer(0));
    r.fault = static_cast<int>(s.integer(1));
    r.diagnoser = s.text(2);
    r.kind = s.text(3);
    r.fault_class = s.text(4);
    r.fault_kind = s.text(5);
    r.target = s.text(6);
    r.magnitude = s.real(7);
    r.start_s = s.real(8);
    r.end_s = s.optional_real(9);
    r.can_isolate = s.integer(10) != 0;
    r.detected = s.integer(11) != 0;
    r.alarm_at_start = s.integer(12) != 0;
    r.detection_delay_s = s.optional_real(13);
    r.isolation_delay_s = s.optional_real(14);
    r.isolated_as = s.text(15);
    r.isolation_correct = s.integer(16) != 0;
    r.removal_delay_s = s.optional_real(17);
    r.correct_isolation_delay_s = s.optional_real(18);
    r.correct_isolation_share = s.real(19);
    r.longest_ambiguity_s = s.real(20);
    rows.push_back(std::move(r));
  }
  return rows;
}

std::vector<FalseAlarmRow> Database::false_alarms() const {
  std::vector<FalseAlarmRow> rows;
  Statement s(db_,
              "SELECT run, diagnoser, count, fault_free_s, alarm_s FROM false_alarms ORDER BY run, "
              "diagnoser");
  while (s.step()) {
    rows.push_back({static_cast<int>(s.integer(0)), s.text(1), static_cast<int>(s.integer(2)),
                    s.real(3), s.real(4)});
  }
  return rows;
}

std::vector<TrackingRow> Database::tracking() const {
  std::vector<TrackingRow> rows;
  Statement s(db_,
              "SELECT run, controller, from_s, rms_rad, peak_rad, settled_rad, lost, lost_s FROM "
              "tracking ORDER BY run, controller");
  while (s.step()) {
    TrackingRow r;
    r.run = static_cast<int>(s.integer(0));
    r.controller = s.text(1);
    r.from_s = s.real(2);
    r.rms_rad = s.real(3);
    r.peak_rad = s.real(4);
    r.settled_rad = s.optional_real(5);
    r.lost = s.integer(6) != 0;
    r.lost_s = s.optional_real(7);
    rows.push_back(std::move(r));
  }
  return rows;
}

std::vector<StepCostRow> Database::step_costs() const {
  std::vector<StepCostRow> rows;
  Statement s(db_, "SELECT diagnoser, kind, total_ns, steps FROM step_cost ORDER BY diagnoser");
  while (s.step()) rows.push_back({s.text(0), s.text(1), s.integer(2), s.integer(3)});
  return rows;
}

std::vector<StepCostRow> Database::run_step_costs(int run) const {
  std::vector<StepCostRow> rows;
  Statement s(db_,
              "SELECT diagnoser, kind, total_ns, steps FROM run_step_cost WHERE run = ?1 "
              "ORDER BY diagnoser");
  s.bind(1, run);
  while (s.step()) rows.push_back({s.text(0), s.text(1), s.integer(2), s.integer(3)});
  return rows;
}

void Database::merge_from(const std::string& part_path) {
  const Database part(part_path);
  const std::optional<CampaignRow> theirs = part.campaign();
  if (!theirs) throw DbError(part_path + ": not a campaign database (no campaign row)");
  bind_campaign(*theirs);
  std::set<int> have = recorded_runs();
  const std::vector<RunRow> runs = part.runs();
  const std::vector<ResultRow> results = part.results();
  const std::vector<FalseAlarmRow> alarms = part.false_alarms();
  const std::vector<TrackingRow> tracking = part.tracking();
  const std::vector<RunRow> mine = this->runs();
  std::size_t r = 0;
  std::size_t a = 0;
  std::size_t tr = 0;
  for (const RunRow& run : runs) {
    std::vector<ResultRow> run_results;
    std::vector<FalseAlarmRow> run_alarms;
    std::vector<TrackingRow> run_tracking;
    for (; tr < tracking.size() && tracking[tr].run <= run.index; ++tr) {
      if (tracking[tr].run == run.index) run_tracking.push_back(tracking[tr]);
    }
    for (; r < results.size() && results[r].run <= run.index; ++r) {
      if (results[r].run == run.index) run_results.push_back(results[r]);
    }
    for (; a < alarms.size() && alarms[a].run <= run.index; ++a) {
      if (alarms[a].run == run.index) run_alarms.push_back(alarms[a]);
    }
    if (have.count(run.index)) {
      for (const RunRow& m : mine) {
        if (m.index == run.index && (m.fingerprint != run.fingerprint || m.status != run.status)) {
          throw DbError(part_path + ": run " + std::to_string(run.index) +
                        " differs from the one already merged (fingerprint " + run.fingerprint +
                        " vs " + m.fingerprint + ")");
        }
      }
      continue;
    }
    write_run(run, run_results, run_alarms, part.run_step_costs(run.index), run_tracking);
    have.insert(run.index);
  }
}

}  // namespace fdisim::campaign
