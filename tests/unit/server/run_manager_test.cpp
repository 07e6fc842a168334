// The run manager (server/run_manager.cpp): the state machine of docs/design.md section 3.4 with
// real runs on worker threads: a run succeeds; a paused run resumes and ends bit for bit where an
// uninterrupted run ends; cancel ends a run; a failing run fails with its reason while another
// run goes on; a full queue refuses submissions; impossible controls conflict. Durability: a
// manager stopped mid-run and started again on the same data directory resumes the run from its
// checkpoint to the same end; an idempotency key replays its submission. Frames reach a viewer's
// slot while it is attached, and an ended run's slot holds its last snapshot.

#include "server/run_manager.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <thread>

#include "server/in_process_executor.hpp"
#include "sim/case/case_json.hpp"
#include "sim/output/snapshot.hpp"
#include "tests/support/scene.hpp"
#include "tests/support/temp_dir.hpp"

namespace riser::server {
namespace {

namespace fs = std::filesystem;
using riser::test::fresh_directory;

Case riser_case(double end_s) {
  Case c = test::preset_case("inelastic", R"({"output": {"snapshot_interval_s": 0.001,
      "checkpoint_interval_s": 0.001}})");
  c.time.end_s = end_s;
  return c;
}

// One worker running cases in process, at most `queue_limit` runs waiting.
RunManager::Config one_worker(const fs::path& data, std::size_t queue_limit = 4) {
  return {.data_dir = data,
          .workers = 1,
          .queue_limit = queue_limit,
          .executor = in_process_executor()};
}

// Polls until the run is in `state` (or 120 s pass).
bool reaches(const RunManager& manager, const std::string& id, RunState state) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < deadline) {
    if (manager.status(id)->state == state) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

TEST(RunManager, RunSucceeds) {
  RunManager manager(one_worker(fresh_directory("succeeds")));
  const SubmitResult submitted = manager.submit(riser_case(0.002));
  ASSERT_EQ(submitted.outcome, Submit::accepted);
  ASSERT_TRUE(reaches(manager, submitted.id, RunState::succeeded));
  EXPECT_TRUE(fs::exists(manager.status(submitted.id)->directory / "results.h5"));
  EXPECT_EQ(manager.cancel(submitted.id), Control::conflict);
  EXPECT_EQ(manager.pause("run-none"), Control::not_found);
}

TEST(RunManager, AManagerWithoutAnExecutorIsRefusedBeforeItOpensTheRegistry) {
  const fs::path data = fresh_directory("no_executor");
  EXPECT_THROW(RunManager({.data_dir = data, .workers = 1}), std::invalid_argument);
  EXPECT_FALSE(fs::exists(data / "registry.sqlite"));
}

TEST(RunManager, PausedRunResumesBitForBit) {
  const Case c = riser_case(0.004);
  RunManager manager(one_worker(fresh_directory("pause")));
  const std::string straight = manager.submit(c).id;
  ASSERT_TRUE(reaches(manager, straight, RunState::succeeded));
  const std::string paused = manager.submit(c).id;
  ASSERT_TRUE(reaches(manager, paused, RunState::running));
  while (manager.status(paused)->progress.steps < 10)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  EXPECT_EQ(manager.pause(paused), Control::ok);
  ASSERT_TRUE(reaches(manager, paused, RunState::paused));
  EXPECT_LT(manager.status(paused)->progress.steps, 80);
  EXPECT_EQ(manager.pause(paused), Control::ok);  // repeating is harmless
  EXPECT_EQ(manager.resume(paused), Control::ok);
  ASSERT_TRUE(reaches(manager, paused, RunState::succeeded));
  const fs::path last = fs::path("snapshots") / "snap_000004.h5";
  const output::Snapshot a = output::read_snapshot(manager.status(straight)->directory / last);
  const output::Snapshot b = output::read_snapshot(manager.status(paused)->directory / last);
  ASSERT_EQ(a.particles.x.size(), b.particles.x.size());
  EXPECT_EQ(std::memcmp(a.particles.x.data(), b.particles.x.data(), a.particles.x.size() * 8), 0);
  EXPECT_EQ(std::memcmp(a.particles.vy.data(), b.particles.vy.data(), a.particles.vy.size() * 8),
            0);
}

TEST(RunManager, CancelFailureAndAFullQueue) {
  RunManager manager(one_worker(fresh_directory("cancel"), 2));
  Case failing = riser_case(0.002);
  failing.gas->solver.algorithm = PressureVelocityAlgorithm::simple;
  failing.gas->solver.max_simple_iterations = 2;
  const std::string failed = manager.submit(failing).id;
  const std::string long_run = manager.submit(riser_case(0.05)).id;
  ASSERT_TRUE(reaches(manager, failed, RunState::failed));
  EXPECT_NE(manager.status(failed)->reason.find("SIMPLE did not converge"), std::string::npos);
  ASSERT_TRUE(reaches(manager, long_run, RunState::running));
  const std::string waiting = manager.submit(riser_case(0.002)).id;
  const std::string also_waiting = manager.submit(riser_case(0.002)).id;
  EXPECT_EQ(manager.submit(riser_case(0.002)).outcome, Submit::queue_full);
  EXPECT_EQ(manager.cancel(waiting), Control::ok);
  EXPECT_EQ(manager.status(waiting)->state, RunState::cancelled);
  EXPECT_EQ(manager.cancel(long_run), Control::ok);
  ASSERT_TRUE(reaches(manager, long_run, RunState::cancelled));
  ASSERT_TRUE(reaches(manager, also_waiting, RunState::succeeded));
  EXPECT_EQ(manager.resume(also_waiting), Control::conflict);
}

bool same_particles(const fs::path& a_file, const fs::path& b_file) {
  const output::Snapshot a = output::read_snapshot(a_file);
  const output::Snapshot b = output::read_snapshot(b_file);
  return a.step == b.step && a.particles.x.size() == b.particles.x.size() &&
         std::memcmp(a.particles.x.data(), b.particles.x.data(), a.particles.x.size() * 8) == 0 &&
         std::memcmp(a.particles.vy.data(), b.particles.vy.data(), a.particles.vy.size() * 8) ==
             0 &&
         std::memcmp(a.particles.spin.data(), b.particles.spin.data(),
                     a.particles.spin.size() * 8) == 0;
}

TEST(RunManager, ARestartResumesInterruptedRunsFromTheirCheckpoint) {
  const fs::path data = fresh_directory("restart");
  const Case c = riser_case(0.004);
  std::string straight, interrupted, waiting;
  {
    RunManager manager(one_worker(data));
    straight = manager.submit(c).id;
    ASSERT_TRUE(reaches(manager, straight, RunState::succeeded));
    interrupted = manager.submit(c).id;
    waiting = manager.submit(riser_case(0.002)).id;
    while (manager.status(interrupted)->progress.steps < 30)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }  // the daemon stops: the running run checkpoints, the waiting one never started
  RunManager restarted(one_worker(data));
  EXPECT_EQ(restarted.recovered(), std::make_pair(2, 0));
  EXPECT_EQ(restarted.status(straight)->state, RunState::succeeded);
  EXPECT_EQ(restarted.status(straight)->steering_etag, "\"steer-0\"") << "an ended run has one too";
  ASSERT_TRUE(reaches(restarted, interrupted, RunState::succeeded));
  ASSERT_TRUE(reaches(restarted, waiting, RunState::succeeded));
  const fs::path last = fs::path("snapshots") / "snap_000004.h5";
  EXPECT_TRUE(same_particles(restarted.status(straight)->directory / last,
                             restarted.status(interrupted)->directory / last));
  const std::string next = restarted.submit(riser_case(0.001)).id;
  EXPECT_GT(next, waiting);  // ids are not reused
}

TEST(RunManager, AChangeIsTakenByARunningOrPausedRunAndRefusedWhenStaleInvalidOrTooLate) {
  RunManager manager(one_worker(fresh_directory("steer")));
  const std::string id = manager.submit(riser_case(0.03)).id;
  EXPECT_EQ(manager.status(id)->steering_etag, "\"steer-0\"");
  const SteerRequest faster{R"({"boundaries":{"bottom":{"inflow_velocity_m_s":8.0}}})", "test",
                            "\"steer-0\""};
  ASSERT_TRUE(reaches(manager, id, RunState::running));
  while (manager.status(id)->progress.steps < 10)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  const SteerResult taken = manager.steer(id, faster);
  ASSERT_EQ(taken.outcome, Steer::taken) << taken.detail;
  EXPECT_GE(taken.step, 10);
  EXPECT_EQ(taken.etag, "\"steer-1\"");
  const CaseParseResult recorded = parse_case(manager.status(id)->case_json);
  ASSERT_TRUE(recorded.ok());
  ASSERT_EQ(recorded.value->schedule.changes.size(), 1u);
  EXPECT_EQ(recorded.value->schedule.changes[0].step, taken.step);
  EXPECT_EQ(manager.steer(id, faster).outcome, Steer::precondition_failed);
  // If-Match is a list of entity tags, compared strongly (RFC 9110 section 13.1.1).
  SteerRequest listed = faster;
  listed.patch = R"({"boundaries":{"bottom":{"inflow_velocity_m_s":8.5}}})";
  listed.if_match = R"("steer-0", W/"steer-1")";
  EXPECT_EQ(manager.steer(id, listed).outcome, Steer::precondition_failed);
  listed.if_match = R"("steer-0", "steer-1")";
  ASSERT_EQ(manager.steer(id, listed).outcome, Steer::taken);
  EXPECT_EQ(manager.status(id)->steering_etag, "\"steer-2\"");
  const SteerResult invalid = manager.steer(id, {R"({"gravity_m_s2":[0,-1]})", "test", {}});
  ASSERT_EQ(invalid.outcome, Steer::invalid);
  EXPECT_TRUE(invalid.errors.front().pointer.starts_with("/gravity_m_s2"))
      << invalid.errors.front().pointer;
  EXPECT_EQ(manager.status(id)->steering_etag, "\"steer-2\"");

  EXPECT_EQ(manager.pause(id), Control::ok);
  ASSERT_TRUE(reaches(manager, id, RunState::paused));
  const std::int64_t paused_at = manager.status(id)->progress.steps;
  const SteerResult later = manager.steer(id, {R"({"time":{"end_s":0.0325}})", "test", {}});
  ASSERT_EQ(later.outcome, Steer::taken) << later.detail;
  EXPECT_EQ(later.step, paused_at);
  EXPECT_EQ(manager.resume(id), Control::ok);
  ASSERT_TRUE(reaches(manager, id, RunState::succeeded));
  EXPECT_EQ(manager.status(id)->progress.steps, 650);
  EXPECT_EQ(manager.steer(id, faster).outcome, Steer::conflict);
  EXPECT_EQ(manager.steer("run-none", faster).outcome, Steer::not_found);
}

TEST(RunManager, ARunThatCannotBeResumedIsMarkedFailedWithTheReason) {
  const fs::path data = fresh_directory("unrecoverable");
  { RunManager manager(one_worker(data)); }  // creates the registry
  {
    Registry registry(data / "registry.sqlite");
    registry.put({"run-000007", "running", R"({"schema_version": 1})",
                  (data / "runs" / "run-000007").string(), "", "", "", 1.8e9, "{}"});
  }
  RunManager restarted(one_worker(data));
  EXPECT_EQ(restarted.recovered(), std::make_pair(1, 1));
  const RunRecord status = *restarted.status("run-000007");
  EXPECT_EQ(status.state, RunState::failed);
  EXPECT_NE(status.reason.find("no longer validates"), std::string::npos) << status.reason;
  EXPECT_EQ(Registry(data / "registry.sqlite").all().front().state, "failed");
  EXPECT_EQ(restarted.submit(riser_case(0.001)).id, "run-000008");
}

TEST(RunManager, AnIdempotencyKeyReplaysItsSubmission) {
  const fs::path data = fresh_directory("idempotency");
  std::string first;
  {
    RunManager manager(one_worker(data));
    first = manager.submit(riser_case(0.001), {"key-a", "digest-1"}).id;
    const SubmitResult again = manager.submit(riser_case(0.001), {"key-a", "digest-1"});
    EXPECT_EQ(again.outcome, Submit::replayed);
    EXPECT_EQ(again.id, first);
    EXPECT_EQ(manager.submit(riser_case(0.001), {"key-a", "digest-2"}).outcome, Submit::key_reused);
    ASSERT_TRUE(reaches(manager, first, RunState::succeeded));
  }
  RunManager restarted(one_worker(data));
  const SubmitResult after_restart = restarted.submit(riser_case(0.001), {"key-a", "digest-1"});
  EXPECT_EQ(after_restart.outcome, Submit::replayed);
  EXPECT_EQ(after_restart.id, first);
  EXPECT_EQ(restarted.list().size(), 1u);
  EXPECT_EQ(restarted.remove(first), Control::ok);
  EXPECT_FALSE(fs::exists(data / "runs" / first));
  EXPECT_EQ(restarted.remove(first), Control::not_found);
  EXPECT_EQ(restarted.submit(riser_case(0.001), {"key-a", "digest-2"}).outcome, Submit::accepted);
}

TEST(RunManager, FramesReachAnAttachedViewerAndAnEndedRunKeepsItsLast) {
  const fs::path data = fresh_directory("frames");
  std::string id;
  std::int64_t steps = 0;
  {
    RunManager manager(one_worker(data));
    id = manager.submit(riser_case(0.004)).id;
    const std::shared_ptr<FrameSlot> slot = manager.frames(id);
    ASSERT_NE(slot, nullptr);
    const auto viewer = slot->attach(1000.0);
    ASSERT_TRUE(viewer.has_value());
    ASSERT_TRUE(reaches(manager, id, RunState::succeeded));
    const RunRecord status = *manager.status(id);
    steps = status.progress.steps;
    EXPECT_GT(slot->latest_sequence(), 1u);
    EXPECT_EQ(slot->latest()->step, steps);
    EXPECT_FALSE(status.latest.empty());
    EXPECT_EQ(steps, status.progress.total_steps);
    EXPECT_GT(status.progress.steps_per_s, 0.0);
    slot->detach(*viewer);
    EXPECT_EQ(manager.frames("run-none"), nullptr);
  }
  RunManager restarted(one_worker(data));
  const std::shared_ptr<FrameSlot> slot = restarted.frames(id);
  ASSERT_NE(slot->latest(), nullptr);
  EXPECT_EQ(slot->latest()->step, steps);
  EXPECT_EQ(restarted.status(id)->progress.steps, steps);
}

}  // namespace
}  // namespace riser::server
