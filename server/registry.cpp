#include "server/registry.hpp"

#include <sqlite3.h>

#include <memory>

namespace riser::server {

void Registry::StatementDeleter::operator()(sqlite3_stmt* statement) const {
  sqlite3_finalize(statement);
}

namespace {

std::string column_text(sqlite3_stmt* statement, int column) {
  const unsigned char* text = sqlite3_column_text(statement, column);
  return text == nullptr ? std::string() : std::string(reinterpret_cast<const char*>(text));
}

void bind(sqlite3_stmt* statement, int index, const std::string& text) {
  sqlite3_bind_text(statement, index, text.c_str(), static_cast<int>(text.size()),
                    SQLITE_TRANSIENT);
}

}  // namespace

Registry::Registry(const std::filesystem::path& file) : file_(file) {
  try {
    if (sqlite3_open(file.c_str(), &db_) != SQLITE_OK) fail("cannot open");
    sqlite3_busy_timeout(db_, 5000);
    execute("PRAGMA journal_mode=WAL");
    execute("PRAGMA synchronous=FULL");
    execute(
        "CREATE TABLE IF NOT EXISTS runs (id TEXT PRIMARY KEY, state TEXT NOT NULL, case_json "
        "TEXT NOT NULL, directory TEXT NOT NULL, reason TEXT NOT NULL DEFAULT '', "
        "idempotency_key TEXT NOT NULL DEFAULT '', request_digest TEXT NOT NULL DEFAULT '', "
        "created_s REAL NOT NULL DEFAULT 0, progress_json TEXT NOT NULL DEFAULT '{}')");
    if (!has_column("runs", "study_id"))
      execute("ALTER TABLE runs ADD COLUMN study_id TEXT NOT NULL DEFAULT ''");
    execute(
        "CREATE TABLE IF NOT EXISTS studies (id TEXT PRIMARY KEY, study_json TEXT NOT NULL, "
        "created_s REAL NOT NULL DEFAULT 0, idempotency_key TEXT NOT NULL DEFAULT '', "
        "request_digest TEXT NOT NULL DEFAULT '', run_ids_json TEXT NOT NULL DEFAULT '[]')");
  } catch (const RegistryError&) {
    sqlite3_close(db_);  // the destructor does not run for a constructor that throws
    throw;
  }
}

Registry::~Registry() {
  sqlite3_close(db_);
}

void Registry::fail(const std::string& what) const {
  throw RegistryError("registry " + file_.string() + ": " + what + ": " +
                      (db_ != nullptr ? sqlite3_errmsg(db_) : "out of memory"));
}

void Registry::execute(const std::string& sql) const {
  char* message = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &message) != SQLITE_OK) {
    const std::string text = message != nullptr ? message : "";
    sqlite3_free(message);
    throw RegistryError("registry " + file_.string() + ": " + text);
  }
}

bool Registry::has_column(const std::string& table, const std::string& column) const {
  const Statement statement = prepare(("PRAGMA table_info(" + table + ")").c_str());
  while (sqlite3_step(statement.get()) == SQLITE_ROW)
    if (column_text(statement.get(), 1) == column) return true;
  return false;
}

namespace {

constexpr const char* kInsertRun =
    "INSERT OR REPLACE INTO runs (id, state, case_json, directory, reason, idempotency_key, "
    "request_digest, created_s, progress_json, study_id) "
    "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10)";

// Binds a run's columns to a statement of kInsertRun and steps it; false when it failed.
bool insert_run(sqlite3_stmt* statement, const RegistryRecord& r) {
  sqlite3_reset(statement);
  const std::string* values[] = {&r.id,     &r.state,           &r.case_json,     &r.directory,
                                 &r.reason, &r.idempotency_key, &r.request_digest};
  for (int k = 0; k < 7; ++k)
    bind(statement, k + 1, *values[k]);
  sqlite3_bind_double(statement, 8, r.created_s);
  bind(statement, 9, r.progress_json);
  bind(statement, 10, r.study_id);
  return sqlite3_step(statement) == SQLITE_DONE;
}

}  // namespace

Registry::Statement Registry::prepare(const char* sql) const {
  sqlite3_stmt* raw = nullptr;
  if (sqlite3_prepare_v2(db_, sql, -1, &raw, nullptr) != SQLITE_OK) fail("cannot prepare a query");
  return Statement(raw);
}

void Registry::put(const RegistryRecord& r) {
  const Statement statement = prepare(kInsertRun);
  if (!insert_run(statement.get(), r)) fail("cannot store run " + r.id);
}

void Registry::put_study_with_runs(const StudyRegistryRecord& study,
                                   const std::vector<RegistryRecord>& runs) {
  execute("BEGIN IMMEDIATE");
  try {
    const Statement insert_study = prepare(
        "INSERT OR REPLACE INTO studies (id, study_json, created_s, idempotency_key, "
        "request_digest, run_ids_json) VALUES (?1, ?2, ?3, ?4, ?5, ?6)");
    bind(insert_study.get(), 1, study.id);
    bind(insert_study.get(), 2, study.study_json);
    sqlite3_bind_double(insert_study.get(), 3, study.created_s);
    bind(insert_study.get(), 4, study.idempotency_key);
    bind(insert_study.get(), 5, study.request_digest);
    bind(insert_study.get(), 6, study.run_ids_json);
    if (sqlite3_step(insert_study.get()) != SQLITE_DONE) fail("cannot store study " + study.id);
    const Statement insert = prepare(kInsertRun);
    for (const RegistryRecord& run : runs)
      if (!insert_run(insert.get(), run)) fail("cannot store run " + run.id + " of " + study.id);
    execute("COMMIT");
  } catch (const RegistryError&) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

void Registry::set_state(const std::string& id, const std::string& state, const std::string& reason,
                         const std::string& progress_json) {
  const Statement statement =
      prepare("UPDATE runs SET state = ?2, reason = ?3, progress_json = ?4 WHERE id = ?1");
  sqlite3_stmt* raw = statement.get();
  bind(raw, 1, id);
  bind(raw, 2, state);
  bind(raw, 3, reason);
  bind(raw, 4, progress_json);
  if (sqlite3_step(raw) != SQLITE_DONE) fail("cannot update run " + id);
  if (sqlite3_changes(db_) != 1)
    throw RegistryError("registry " + file_.string() + ": no run " + id);
}

void Registry::set_case(const std::string& id, const std::string& case_json) {
  const Statement statement = prepare("UPDATE runs SET case_json = ?2 WHERE id = ?1");
  sqlite3_stmt* raw = statement.get();
  bind(raw, 1, id);
  bind(raw, 2, case_json);
  if (sqlite3_step(raw) != SQLITE_DONE) fail("cannot update the case of run " + id);
  if (sqlite3_changes(db_) != 1)
    throw RegistryError("registry " + file_.string() + ": no run " + id);
}

void Registry::remove(const std::string& id) {
  const Statement statement = prepare("DELETE FROM runs WHERE id = ?1");
  sqlite3_stmt* raw = statement.get();
  bind(raw, 1, id);
  if (sqlite3_step(raw) != SQLITE_DONE) fail("cannot delete run " + id);
}

std::vector<RegistryRecord> Registry::all() const {
  const Statement statement = prepare(
      "SELECT id, state, case_json, directory, reason, idempotency_key, "
      "request_digest, created_s, progress_json, study_id FROM runs ORDER BY id");
  sqlite3_stmt* raw = statement.get();
  std::vector<RegistryRecord> records;
  int status = SQLITE_ROW;
  while ((status = sqlite3_step(raw)) == SQLITE_ROW) {
    records.push_back({column_text(raw, 0), column_text(raw, 1), column_text(raw, 2),
                       column_text(raw, 3), column_text(raw, 4), column_text(raw, 5),
                       column_text(raw, 6), sqlite3_column_double(raw, 7), column_text(raw, 8),
                       column_text(raw, 9)});
  }
  if (status != SQLITE_DONE) fail("cannot read the runs");
  return records;
}

void Registry::remove_study(const std::string& id) {
  const Statement statement = prepare("DELETE FROM studies WHERE id = ?1");
  sqlite3_stmt* raw = statement.get();
  bind(raw, 1, id);
  if (sqlite3_step(raw) != SQLITE_DONE) fail("cannot delete study " + id);
}

std::vector<StudyRegistryRecord> Registry::all_studies() const {
  const Statement statement = prepare(
      "SELECT id, study_json, created_s, idempotency_key, request_digest, "
      "run_ids_json FROM studies ORDER BY id");
  sqlite3_stmt* raw = statement.get();
  std::vector<StudyRegistryRecord> records;
  int status = SQLITE_ROW;
  while ((status = sqlite3_step(raw)) == SQLITE_ROW) {
    records.push_back({column_text(raw, 0), column_text(raw, 1), sqlite3_column_double(raw, 2),
                       column_text(raw, 3), column_text(raw, 4), column_text(raw, 5)});
  }
  if (status != SQLITE_DONE) fail("cannot read the studies");
  return records;
}

void Registry::probe_write() {
  execute("CREATE TABLE IF NOT EXISTS probe (id INTEGER PRIMARY KEY, written INTEGER NOT NULL)");
  execute("INSERT OR REPLACE INTO probe (id, written) VALUES (1, unixepoch())");
}

std::string Registry::journal_mode() const {
  const Statement statement = prepare("PRAGMA journal_mode");
  sqlite3_stmt* raw = statement.get();
  if (sqlite3_step(raw) != SQLITE_ROW) fail("cannot read the journal mode");
  return column_text(raw, 0);
}

}  // namespace riser::server
