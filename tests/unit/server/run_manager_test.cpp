// The run manager (server/run_manager.cpp): the state machine of DESIGN.md section 3 with real
// runs on worker threads: a run succeeds; a paused run resumes and ends bit for bit where an
// uninterrupted run ends; cancel ends a run; a failing run fails with its reason while another
// run goes on; a full queue refuses submissions; impossible controls conflict.

#include "server/run_manager.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <thread>

#include "sim/output/snapshot.hpp"
#include "tests/support/scene.hpp"

namespace riser::server {
namespace {

namespace fs = std::filesystem;

fs::path fresh(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("riser_run_manager_test_" + name);
  fs::remove_all(dir);
  return dir;
}

Case riser_case(double end_s) {
  Case c = test::preset_case("inelastic", R"({"output": {"snapshot_interval_s": 0.001,
      "checkpoint_interval_s": 0.001}})");
  c.time.end_s = end_s;
  return c;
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
  RunManager manager({fresh("succeeds"), 1, 4});
  const SubmitResult submitted = manager.submit(riser_case(0.002));
  ASSERT_EQ(submitted.outcome, Submit::accepted);
  ASSERT_TRUE(reaches(manager, submitted.id, RunState::succeeded));
  EXPECT_TRUE(fs::exists(manager.status(submitted.id)->directory / "results.h5"));
  EXPECT_EQ(manager.cancel(submitted.id), Control::conflict);
  EXPECT_EQ(manager.pause("run-none"), Control::not_found);
}

TEST(RunManager, PausedRunResumesBitForBit) {
  const Case c = riser_case(0.004);
  RunManager manager({fresh("pause"), 1, 4});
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
  RunManager manager({fresh("cancel"), 1, 2});
  Case failing = riser_case(0.002);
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

}  // namespace
}  // namespace riser::server
