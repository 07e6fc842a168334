// A run with its files (sim/run/case_run.cpp): a run stopped at a step boundary and resumed from
// its checkpoint file ends bit for bit where an uninterrupted run ends (docs/design.md
// section 4.3), a failing run ends as failed with its reason in results.h5 and results.json, and a
// checkpoint of another case is refused.

#include "sim/run/case_run.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "sim/core/text_file.hpp"
#include "sim/output/snapshot.hpp"
#include "tests/support/scene.hpp"
#include "tests/support/temp_dir.hpp"

namespace riser {
namespace {

namespace fs = std::filesystem;
using riser::test::fresh_directory;

Case short_case() {
  return test::preset_case("inelastic", R"({"time": {"end_s": 0.003},
      "output": {"snapshot_interval_s": 0.001, "checkpoint_interval_s": 0.001}})");
}

template <typename T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

TEST(CaseRun, StoppedAndResumedEqualsUninterrupted) {
  const Case c = short_case();
  RunOptions straight;
  straight.directory = fresh_directory("straight");
  const RunOutcome whole = run_case(c, straight);
  ASSERT_EQ(whole.status, RunStatus::succeeded);

  RunOptions interrupted;
  interrupted.directory = fresh_directory("interrupted");
  int steps = 0;
  interrupted.should_stop = [&steps] { return ++steps == 25; };
  const RunOutcome first = run_case(c, interrupted);
  ASSERT_EQ(first.status, RunStatus::stopped);
  EXPECT_EQ(first.steps, 25);
  EXPECT_TRUE(fs::exists(interrupted.directory / "checkpoint.bin"));
  interrupted.should_stop = nullptr;
  interrupted.resume = true;
  const RunOutcome second = run_case(c, interrupted);
  ASSERT_EQ(second.status, RunStatus::succeeded);
  EXPECT_EQ(second.steps, whole.steps);
  EXPECT_EQ(second.snapshots, whole.snapshots);

  const fs::path last = fs::path("snapshots") / "snap_000003.h5";
  const output::Snapshot a = output::read_snapshot(straight.directory / last);
  const output::Snapshot b = output::read_snapshot(interrupted.directory / last);
  EXPECT_EQ(a.step, b.step);
  EXPECT_TRUE(same_bits(a.particles.id, b.particles.id));
  EXPECT_TRUE(same_bits(a.particles.x, b.particles.x));
  EXPECT_TRUE(same_bits(a.particles.vy, b.particles.vy));
  EXPECT_TRUE(same_bits(a.particles.spin, b.particles.spin));
  ASSERT_EQ(a.fields.size(), b.fields.size());
  for (std::size_t f = 0; f < a.fields.size(); ++f)
    EXPECT_TRUE(same_bits(a.fields[f].values, b.fields[f].values)) << a.fields[f].name;
}

TEST(CaseRun, CheckpointOfAnotherCaseIsRefused) {
  RunOptions options;
  options.directory = fresh_directory("other");
  int steps = 0;
  options.should_stop = [&steps] { return ++steps == 3; };
  ASSERT_EQ(run_case(short_case(), options).status, RunStatus::stopped);
  options.resume = true;
  options.should_stop = nullptr;
  Case other = short_case();
  other.seed = 2;
  try {
    run_case(other, options);
    ADD_FAILURE() << "resumed another case's checkpoint";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("belongs to another case"), std::string::npos)
        << error.what();
  }
}

TEST(CaseRun, FailingRunEndsAsFailedWithItsReason) {
  // Two SIMPLE iterations cannot converge the first step of the riser.
  Case c = short_case();
  c.gas->solver.algorithm = PressureVelocityAlgorithm::simple;
  c.gas->solver.max_simple_iterations = 2;
  RunOptions options;
  options.directory = fresh_directory("failing");
  const RunOutcome outcome = run_case(c, options);
  EXPECT_EQ(outcome.status, RunStatus::failed);
  EXPECT_NE(outcome.reason.find("SIMPLE did not converge"), std::string::npos) << outcome.reason;
  EXPECT_TRUE(fs::exists(options.directory / "results.h5"));
  EXPECT_EQ(outcome.steps, 1);  // the step that failed
  // Its summary for the browser says the same, beside it.
  const std::optional<std::string> summary = read_text_file(options.directory / "results.json");
  ASSERT_TRUE(summary);
  const nlohmann::json json = nlohmann::json::parse(*summary);
  EXPECT_EQ(json["attributes"]["status"], "failed");
  EXPECT_EQ(json["attributes"]["reason"], outcome.reason);
  EXPECT_EQ(json["groups"]["/steady"]["stationary"], "no");
}

}  // namespace
}  // namespace riser
