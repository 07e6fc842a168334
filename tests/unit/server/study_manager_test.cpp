// The study manager (server/study_manager.cpp): a study's runs are queued all at once as runs of
// the study, in the order of Study::runs(); a study and its runs survive a restart of the daemon
// on the same data directory, its runs going on; a study that cannot be stored leaves nothing; a
// study stored in part (by riserd before studies were one transaction) is dropped.

#include "server/study_manager.hpp"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include "server/in_process_executor.hpp"
#include "tests/support/temp_dir.hpp"

namespace riser::server {
namespace {

using riser::test::fresh_directory;

constexpr std::string_view kStudy = R"({"name": "two", "base": {"preset": "resting_bed",
  "overrides": {"time": {"end_s": 30}}},
  "members": [{"name": "e 0.5", "patch": {"collisions": {"particle_particle": {"restitution": 0.5}}}},
              {"name": "e 0.9", "patch": {}}], "seeds": 2, "first_seed": 7})";

// No worker: the runs stay queued, so what is recovered is exactly what was submitted.
RunManager::Config no_workers(const std::filesystem::path& data) {
  return {.data_dir = data, .workers = 0, .executor = in_process_executor()};
}

Study two_members() {
  StudyParseResult parsed = parse_study(kStudy);
  EXPECT_TRUE(parsed.ok());
  return std::move(*parsed.value);
}

TEST(StudyManager, RunsAreQueuedInTheOrderOfTheStudyAndSurviveARestart) {
  const std::filesystem::path data = fresh_directory("restart") / "data";
  std::vector<std::string> ids;
  std::string study_id;
  {
    RunManager runs(no_workers(data));
    StudyManager studies(runs, {});
    const SubmitResult submitted = studies.submit(two_members(), std::string(kStudy));
    ASSERT_EQ(submitted.outcome, Submit::accepted);
    study_id = submitted.id;
    const StudyView view = *studies.get(study_id);
    ASSERT_EQ(view.runs.size(), 4u);
    const std::int64_t seeds[] = {7, 8, 7, 8};
    for (std::size_t k = 0; k < 4; ++k) {
      EXPECT_EQ(view.runs[k].member, k / 2);
      EXPECT_EQ(view.runs[k].seed, seeds[k]);
      ASSERT_TRUE(view.runs[k].run);
      EXPECT_EQ(view.runs[k].run->study_id, study_id);
      EXPECT_EQ(view.runs[k].run->state, RunState::queued);
      ids.push_back(view.runs[k].run_id);
    }
    EXPECT_EQ(runs.queue_depth(), 4u);
  }
  RunManager runs(no_workers(data));
  const StudyManager studies(runs, {});
  const std::optional<StudyView> recovered = studies.get(study_id);
  ASSERT_TRUE(recovered);
  EXPECT_EQ(recovered->study.name, "two");
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(recovered->runs[k].run_id, ids[k]);
    ASSERT_TRUE(recovered->runs[k].run);
    EXPECT_EQ(recovered->runs[k].run->state, RunState::queued);
  }
  EXPECT_EQ(runs.queue_depth(), 4u) << "the runs go on after the restart";
}

TEST(StudyManager, AStudyThatCannotBeStoredLeavesNoRunAndNoId) {
  const std::filesystem::path data = fresh_directory("unstorable") / "data";
  RunManager runs(no_workers(data));
  StudyManager studies(runs, {});
  {
    // A trigger refuses the fourth run's row as a full disk would refuse its page.
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open((data / "registry.sqlite").c_str(), &db), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(db,
                           "CREATE TRIGGER full BEFORE INSERT ON runs WHEN NEW.id = 'run-000004' "
                           "BEGIN SELECT RAISE(ABORT, 'database or disk is full'); END",
                           nullptr, nullptr, nullptr),
              SQLITE_OK);
    EXPECT_THROW(studies.submit(two_members(), std::string(kStudy), {"key-1", "digest-1"}),
                 RegistryError);
    ASSERT_EQ(sqlite3_exec(db, "DROP TRIGGER full", nullptr, nullptr, nullptr), SQLITE_OK);
    sqlite3_close(db);
  }
  EXPECT_TRUE(runs.list().empty()) << "no run of the refused study may exist, or compute";
  EXPECT_EQ(runs.queue_depth(), 0u);
  EXPECT_TRUE(studies.list().empty());
  const SubmitResult retried =
      studies.submit(two_members(), std::string(kStudy), {"key-1", "digest-1"});
  EXPECT_EQ(retried.outcome, Submit::accepted) << "the key was never used: a retry is new";
  EXPECT_EQ(retried.id, "study-000001") << "the refused study took no id";
  EXPECT_EQ(studies.get(retried.id)->runs.size(), 4u);
  EXPECT_EQ(runs.queue_depth(), 4u);
}

TEST(StudyManager, AStudyStoredInPartByAnOlderRiserdIsDroppedAndItsRunsCancelled) {
  const std::filesystem::path data = fresh_directory("partial") / "data";
  {
    RunManager runs(no_workers(data));
    std::vector<Case> cases;
    for (const StudyRun& run : two_members().runs())
      cases.push_back(run.spec);
    std::optional<RunManager::StudyRuns> reserved = runs.reserve_study_runs(cases, "study-000001");
    ASSERT_TRUE(reserved);
    // What the older riserd left after a crash: the row with no ids, and two of four runs.
    std::vector<RegistryRecord> first_two(reserved->records().begin(),
                                          reserved->records().begin() + 2);
    Registry registry(data / "registry.sqlite");
    registry.put_study_with_runs({"study-000001", std::string(kStudy), 1.8e9, "key", "d", "[]"},
                                 first_two);
  }
  RunManager runs(no_workers(data));
  StudyManager studies(runs, {});
  EXPECT_FALSE(studies.get("study-000001")) << "a partial study is never replayed as whole";
  const std::vector<RunRecord> left = runs.list();
  ASSERT_EQ(left.size(), 2u);
  for (const RunRecord& run : left)
    EXPECT_EQ(run.state, RunState::cancelled) << run.id;
  EXPECT_EQ(runs.queue_depth(), 0u);
  const SubmitResult again = studies.submit(two_members(), std::string(kStudy), {"key", "d"});
  EXPECT_EQ(again.outcome, Submit::accepted) << "its key is free again";
  EXPECT_EQ(again.id, "study-000002");
}

}  // namespace
}  // namespace riser::server
