#pragma once

// The daemon's registry of runs in SQLite (WAL journal, full sync on commit): a submission the
// daemon has acknowledged is on disk and survives a crash (docs/design.md section 3.5). Two
// tables: runs(id, state, case_json, directory, reason, idempotency_key, request_digest,
// created_s, progress_json, study_id) and studies(id, study_json, created_s, idempotency_key,
// request_digest, run_ids_json); a study is written with its runs in one transaction. The
// sqlite3 API stays in registry.cpp.

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

struct sqlite3;
struct sqlite3_stmt;

namespace riser::server {

class RegistryError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RegistryRecord {
  std::string id;
  std::string state;
  std::string case_json;  // the resolved case
  std::string directory;
  std::string reason;
  std::string idempotency_key;  // empty when the submission had none
  std::string request_digest;   // of the submitted body, to tell a retry from a reused key
  double created_s = 0.0;       // Unix time of the submission
  std::string progress_json;    // the progress at the last change of state
  std::string study_id;         // the study the run belongs to; empty for a run of its own

  friend bool operator==(const RegistryRecord&, const RegistryRecord&) = default;
};

struct StudyRegistryRecord {
  std::string id;
  std::string study_json;  // as submitted
  double created_s = 0.0;
  std::string idempotency_key, request_digest;
  std::string run_ids_json;  // the runs' ids, in the order of Study::runs()

  friend bool operator==(const StudyRegistryRecord&, const StudyRegistryRecord&) = default;
};

class Registry {
 public:
  // Opens or creates the database; throws RegistryError naming the file.
  explicit Registry(const std::filesystem::path& file);
  ~Registry();
  Registry(const Registry&) = delete;
  Registry& operator=(const Registry&) = delete;

  // Inserts or replaces a run; on disk when it returns.
  void put(const RegistryRecord& record);
  void set_state(const std::string& id, const std::string& state, const std::string& reason,
                 const std::string& progress_json);
  // The run's case as it goes on: its schedule grown by the changes steered into it.
  void set_case(const std::string& id, const std::string& case_json);
  void remove(const std::string& id);
  // Every run, in id order.
  std::vector<RegistryRecord> all() const;
  // Inserts or replaces a study and its runs in one transaction: on disk, all of them, when it
  // returns; none of them when it throws (or the process dies before).
  void put_study_with_runs(const StudyRegistryRecord& study,
                           const std::vector<RegistryRecord>& runs);
  void remove_study(const std::string& id);
  // Every study, in id order.
  std::vector<StudyRegistryRecord> all_studies() const;
  // Writes one row of a table of its own and commits: whether the registry can be written now
  // (after a full disk, once space is free again); throws RegistryError when it cannot.
  void probe_write();
  // The journal mode SQLite reports ("wal").
  std::string journal_mode() const;

 private:
  struct StatementDeleter {
    void operator()(sqlite3_stmt* statement) const;
  };
  using Statement = std::unique_ptr<sqlite3_stmt, StatementDeleter>;

  Statement prepare(const char* sql) const;
  void execute(const std::string& sql) const;
  bool has_column(const std::string& table, const std::string& column) const;
  [[noreturn]] void fail(const std::string& what) const;

  std::filesystem::path file_;
  sqlite3* db_ = nullptr;
};

}  // namespace riser::server
