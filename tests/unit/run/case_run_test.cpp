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
#include "sim/output/results.hpp"
#include "sim/output/snapshot.hpp"
#include "sim/run/run_directory.hpp"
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

// Runs short_case() into `directory`, taking `change` when the run has made `at_step` steps.
RunOutcome run_steered_at(const fs::path& directory, const SteeringChange& change,
                          std::int64_t at_step,
                          std::vector<std::pair<std::int64_t, double>>& heard) {
  RunOptions options;
  options.directory = directory;
  std::int64_t steps = 0;
  bool given = false;
  options.on_progress = [&steps](const RunProgress& p) { steps = p.steps; };
  options.take_steering = [&]() -> std::optional<SteeringChange> {
    if (given || steps != at_step) return std::nullopt;
    given = true;
    return change;
  };
  options.on_steered = [&heard](std::int64_t step, double time_s) {
    heard.emplace_back(step, time_s);
  };
  return run_case(short_case(), options);
}

TEST(CaseRun, ASteeredChangeIsTakenAtAStepBoundaryLoggedAndRepeatsExactly) {
  const std::string patch = R"({"boundaries": {"bottom": {"inflow_velocity_m_s": 7.5}}})";
  const SteeringChange change{.next = test::preset_case("inelastic", R"({"time": {"end_s": 0.003},
          "output": {"snapshot_interval_s": 0.001, "checkpoint_interval_s": 0.001},
          "boundaries": {"bottom": {"inflow_velocity_m_s": 7.5}}})"),
                              .patch = patch,
                              .origin = "test"};
  std::vector<std::pair<std::int64_t, double>> heard;
  const fs::path first = fresh_directory("steered_a");
  ASSERT_EQ(run_steered_at(first, change, 25, heard).status, RunStatus::succeeded);
  ASSERT_EQ(heard.size(), 1u);
  EXPECT_EQ(heard[0].first, 25);
  EXPECT_NEAR(heard[0].second, 25 * 5e-5, 1e-15);
  const nlohmann::json line =
      nlohmann::json::parse(read_text_file(first / "steering.jsonl").value_or("null"));
  EXPECT_EQ(line["step"], 25);
  EXPECT_EQ(line["patch"], nlohmann::json::parse(patch));
  EXPECT_EQ(line["origin"], "test");
  EXPECT_EQ(output::read_results_attribute(first / "results.h5", "steering"),
            read_text_file(first / "steering.jsonl"));

  // The same change at the same step gives the same run, bit for bit; at another step, another.
  const fs::path again = fresh_directory("steered_b");
  ASSERT_EQ(run_steered_at(again, change, 25, heard).status, RunStatus::succeeded);
  const auto last_velocities = [](const fs::path& directory) {
    return output::read_snapshot(directory / "snapshots" / snapshot_name(3)).particles.vy;
  };
  EXPECT_TRUE(same_bits(last_velocities(first), last_velocities(again)));
  const fs::path later = fresh_directory("steered_c");
  ASSERT_EQ(run_steered_at(later, change, 40, heard).status, RunStatus::succeeded);
  EXPECT_FALSE(same_bits(last_velocities(first), last_velocities(later)));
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
