// The study manager (server/study_manager.cpp): a study's runs are queued all at once as runs of
// the study, in the order of Study::runs(); a study and its runs survive a restart of the daemon
// on the same data directory, its runs going on; a study whose runs were queued before their ids
// were recorded (a crash in between) finds them by their study id.

#include "server/study_manager.hpp"

#include <gtest/gtest.h>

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

TEST(StudyManager, RunsQueuedBeforeTheirIdsWereRecordedAreFoundByTheirStudy) {
  const std::filesystem::path data = fresh_directory("crash") / "data";
  std::vector<std::string> ids;
  {
    RunManager runs(no_workers(data));
    std::vector<Case> cases;
    for (const StudyRun& run : two_members().runs())
      cases.push_back(run.spec);
    ids = *runs.submit_study_runs(cases, "study-000001");
    Registry registry(data / "registry.sqlite");
    registry.put_study({"study-000001", std::string(kStudy), 1.8e9, "", "", "[]"});
  }
  RunManager runs(no_workers(data));
  const StudyManager studies(runs, {});
  const std::optional<StudyView> recovered = studies.get("study-000001");
  ASSERT_TRUE(recovered);
  ASSERT_EQ(recovered->runs.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k)
    EXPECT_EQ(recovered->runs[k].run_id, ids[k]);
}

}  // namespace
}  // namespace riser::server
