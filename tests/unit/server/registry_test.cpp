// The registry (server/registry.cpp): runs and studies stored in SQLite with a WAL journal read
// back after the database is closed and opened again (every column), a study stored with its runs
// in one transaction or not at all, state updates, removal, a registry of the layout before
// studies opened with its runs kept, and clear errors for a run that is not there or a file that
// cannot be opened.

#include "server/registry.hpp"

#include <gtest/gtest.h>
#include <sqlite3.h>

namespace riser::server {
namespace {

namespace fs = std::filesystem;

TEST(Registry, StudiesSurviveReopeningAndRunsKnowTheirStudy) {
  const fs::path file = fs::temp_directory_path() / "riser_registry_studies_test.sqlite";
  fs::remove(file);
  const StudyRegistryRecord study{"study-000001", R"({"name": "sweep"})",           1.8e9, "key-s",
                                  "digest-s",     R"(["run-000001", "run-000002"])"};
  const RegistryRecord member{"run-000001", "queued", "{}", "runs/run-000001", "", "",
                              "",           1.8e9,    "{}", "study-000001"};
  {
    Registry registry(file);
    registry.put_study_with_runs(study, {member});
    registry.put_study_with_runs({"study-000002", "{}", 1.8e9, "", "", "[]"}, {});
    registry.remove_study("study-000002");
  }
  const Registry reopened(file);
  EXPECT_EQ(reopened.all_studies(), std::vector<StudyRegistryRecord>{study});
  EXPECT_EQ(reopened.all(), std::vector<RegistryRecord>{member});
}

TEST(Registry, AStudyIsStoredWithAllItsRunsOrNotAtAll) {
  const fs::path file = fs::temp_directory_path() / "riser_registry_study_transaction.sqlite";
  fs::remove(file);
  std::vector<RegistryRecord> runs;
  for (const char* id : {"run-000001", "run-000002", "run-000003"})
    runs.push_back({id, "queued", "{}", id, "", "", "", 1.8e9, "{}", "study-000001"});
  const StudyRegistryRecord study{"study-000001", "{}", 1.8e9, "", "", "[]"};
  Registry registry(file);
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(file.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db,
                         "CREATE TRIGGER full BEFORE INSERT ON runs WHEN NEW.id = 'run-000003' "
                         "BEGIN SELECT RAISE(ABORT, 'database or disk is full'); END",
                         nullptr, nullptr, nullptr),
            SQLITE_OK);
  EXPECT_THROW(registry.put_study_with_runs(study, runs), RegistryError);
  EXPECT_TRUE(registry.all_studies().empty());
  EXPECT_TRUE(registry.all().empty()) << "the two runs before the failure are rolled back";
  ASSERT_EQ(sqlite3_exec(db, "DROP TRIGGER full", nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(db);
  registry.put_study_with_runs(study, runs);
  EXPECT_EQ(registry.all_studies().size(), 1u);
  EXPECT_EQ(registry.all(), runs);
}

TEST(Registry, ARegistryFromBeforeStudiesKeepsItsRuns) {
  const fs::path file = fs::temp_directory_path() / "riser_registry_old_layout_test.sqlite";
  fs::remove(file);
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(file.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db,
                         "CREATE TABLE runs (id TEXT PRIMARY KEY, state TEXT NOT NULL, case_json "
                         "TEXT NOT NULL, directory TEXT NOT NULL, reason TEXT NOT NULL DEFAULT '', "
                         "idempotency_key TEXT NOT NULL DEFAULT '', request_digest TEXT NOT NULL "
                         "DEFAULT '', created_s REAL NOT NULL DEFAULT 0, progress_json TEXT NOT "
                         "NULL DEFAULT '{}'); INSERT INTO runs (id, state, case_json, directory) "
                         "VALUES ('run-000007', 'succeeded', '{}', 'runs/run-000007')",
                         nullptr, nullptr, nullptr),
            SQLITE_OK);
  sqlite3_close(db);
  const Registry registry(file);
  const std::vector<RegistryRecord> runs = registry.all();
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].id, "run-000007");
  EXPECT_EQ(runs[0].state, "succeeded");
  EXPECT_EQ(runs[0].study_id, "");
  EXPECT_TRUE(registry.all_studies().empty());
}

TEST(Registry, RunsSurviveReopeningAndStateUpdates) {
  const fs::path file = fs::temp_directory_path() / "riser_registry_test.sqlite";
  fs::remove(file);
  const RegistryRecord first{"run-000001",      "queued", R"({"name": "a"})",
                             "runs/run-000001", "",       "key-1",
                             "digest-1",        1.8e9,    "{}"};
  const RegistryRecord second{"run-000002",      "running", R"({"name": "b"})",
                              "runs/run-000002", "",        "",
                              "digest-2",        1.8e9 + 1, "{}"};
  const RegistryRecord third{"run-000003",      "queued",  R"({"name": "c"})",
                             "runs/run-000003", "",        "",
                             "digest-3",        1.8e9 + 2, "{}"};
  {
    Registry registry(file);
    EXPECT_EQ(registry.journal_mode(), "wal");
    registry.put(second);
    registry.put(first);
    registry.put(third);
    registry.remove("run-000003");
    registry.set_state("run-000002", "failed", "gas solver: SIMPLE did not converge",
                       R"({"steps": 12})");
    EXPECT_THROW(registry.set_state("run-000009", "failed", "", "{}"), RegistryError);
  }
  Registry reopened(file);
  const std::vector<RegistryRecord> runs = reopened.all();
  ASSERT_EQ(runs.size(), 2U);
  EXPECT_EQ(runs[0], first);
  EXPECT_EQ(runs[1].state, "failed");
  EXPECT_EQ(runs[1].reason, "gas solver: SIMPLE did not converge");
  EXPECT_EQ(runs[1].case_json, second.case_json);
  EXPECT_EQ(runs[1].progress_json, R"({"steps": 12})");
  EXPECT_EQ(runs[1].created_s, second.created_s);
}

TEST(Registry, UnopenableFileIsAClearError) {
  try {
    Registry registry("/nonexistent-directory/registry.sqlite");
    ADD_FAILURE() << "opened a database in a missing directory";
  } catch (const RegistryError& error) {
    EXPECT_NE(std::string(error.what()).find("/nonexistent-directory/registry.sqlite"),
              std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace riser::server
