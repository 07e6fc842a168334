// A run with its files (sim/run/case_run.cpp): a run stopped at a step boundary and resumed from
// its checkpoint file ends bit for bit where an uninterrupted run ends (docs/design.md
// section 4.3), a failing run ends as failed with its reason in results.h5 and results.json, and a
// checkpoint of another case is refused.

#include "sim/run/case_run.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "sim/case/case_json.hpp"
#include "sim/case/case_schedule.hpp"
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

// Runs `c` into `directory`, giving `change` to take_steering once the run has made `at_step`
// steps; what on_steered hears goes to `heard`.
RunOutcome run_steered_at(const Case& c, const fs::path& directory, const SteeringChange& change,
                          std::int64_t at_step, std::vector<SteeringTaken>& heard) {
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
  options.on_steered = [&heard](const SteeringTaken& taken) { heard.push_back(taken); };
  return run_case(c, options);
}

std::vector<double> last_velocities(const fs::path& directory) {
  return output::read_snapshot(directory / "snapshots" / snapshot_name(3)).particles.vy;
}

Case parsed_case(const std::string& json) {
  CaseParseResult parsed = parse_case(json);
  EXPECT_TRUE(parsed.ok()) << (parsed.ok() ? "" : parsed.errors.front().to_string());
  return parsed.ok() ? std::move(*parsed.value) : Case{};
}

const SteeringChange kFasterGas{R"({"boundaries": {"bottom": {"inflow_velocity_m_s": 7.5}}})",
                                "test"};

TEST(CaseRun, ASteeredChangeIsTakenAtAStepBoundaryLoggedAndRepeatsExactly) {
  std::vector<SteeringTaken> heard;
  const fs::path first = fresh_directory("steered_a");
  ASSERT_EQ(run_steered_at(short_case(), first, kFasterGas, 25, heard).status,
            RunStatus::succeeded);
  ASSERT_EQ(heard.size(), 1u);
  EXPECT_TRUE(heard[0].live);
  EXPECT_EQ(heard[0].error, "");
  EXPECT_EQ(heard[0].step, 25);
  EXPECT_NEAR(heard[0].time_s, 25 * 5e-5, 1e-15);
  const nlohmann::json line =
      nlohmann::json::parse(read_text_file(first / "steering.jsonl").value_or("null"));
  EXPECT_EQ(line["step"], 25);
  EXPECT_EQ(line["patch"], nlohmann::json::parse(kFasterGas.patch));
  EXPECT_EQ(line["origin"], "test");
  EXPECT_EQ(output::read_results_attribute(first / "results.h5", "steering"),
            read_text_file(first / "steering.jsonl"));
  // The case on_steered hears is the run's case with the change in its schedule.
  const Case steered = parsed_case(heard[0].case_json);
  ASSERT_EQ(steered.schedule.changes.size(), 1u);
  EXPECT_EQ(steered.schedule.changes[0].step, 25);

  // The same change at the same step gives the same run, bit for bit; at another step, another.
  const fs::path again = fresh_directory("steered_b");
  ASSERT_EQ(run_steered_at(short_case(), again, kFasterGas, 25, heard).status,
            RunStatus::succeeded);
  EXPECT_TRUE(same_bits(last_velocities(first), last_velocities(again)));
  const fs::path later = fresh_directory("steered_c");
  ASSERT_EQ(run_steered_at(short_case(), later, kFasterGas, 40, heard).status,
            RunStatus::succeeded);
  EXPECT_FALSE(same_bits(last_velocities(first), last_velocities(later)));
}

TEST(CaseRun, TheCaseOfASteeredRunsResultsReplaysItBitForBit) {
  std::vector<SteeringTaken> heard;
  const fs::path steered = fresh_directory("replay_steered");
  ASSERT_EQ(run_steered_at(short_case(), steered, kFasterGas, 25, heard).status,
            RunStatus::succeeded);
  const std::optional<std::string> case_json =
      output::read_results_attribute(steered / "results.h5", "case");
  ASSERT_TRUE(case_json);
  RunOptions replay;
  replay.directory = fresh_directory("replay");
  ASSERT_EQ(run_case(parsed_case(*case_json), replay).status, RunStatus::succeeded);
  EXPECT_TRUE(same_bits(last_velocities(steered), last_velocities(replay.directory)));
  EXPECT_EQ(read_text_file(steered / "steering.jsonl"),
            read_text_file(replay.directory / "steering.jsonl"));
}

TEST(CaseRun, AChangeOfAMemberThatIsNotSteerableIsRefusedAndTheRunGoesOnUnchanged) {
  std::vector<SteeringTaken> heard;
  const fs::path refused = fresh_directory("steer_refused");
  ASSERT_EQ(run_steered_at(short_case(), refused, {R"({"seed": 7})", "test"}, 10, heard).status,
            RunStatus::succeeded);
  ASSERT_EQ(heard.size(), 1u);
  EXPECT_NE(heard[0].error.find("/seed"), std::string::npos) << heard[0].error;
  EXPECT_FALSE(fs::exists(refused / "steering.jsonl"));
  RunOptions plain;
  plain.directory = fresh_directory("steer_refused_plain");
  ASSERT_EQ(run_case(short_case(), plain).status, RunStatus::succeeded);
  EXPECT_TRUE(same_bits(last_velocities(refused), last_velocities(plain.directory)));
}

// A change given to a paused run goes into its case's schedule at the step it paused at; the
// resumed run takes it there, as the same change steered into a running run at that step.
TEST(CaseRun, AChangeAddedToAPausedRunsCaseIsTakenWhereItResumes) {
  RunOptions paused;
  paused.directory = fresh_directory("paused_then_changed");
  int steps = 0;
  paused.should_stop = [&steps] { return ++steps == 25; };
  ASSERT_EQ(run_case(short_case(), paused).status, RunStatus::stopped);
  Case changed = short_case();
  changed.schedule.changes.push_back({25, std::nullopt, kFasterGas.patch, "test"});
  paused.should_stop = nullptr;
  paused.resume = true;
  ASSERT_EQ(run_case(changed, paused).status, RunStatus::succeeded);

  std::vector<SteeringTaken> heard;
  const fs::path live = fresh_directory("changed_while_running");
  ASSERT_EQ(run_steered_at(short_case(), live, kFasterGas, 25, heard).status, RunStatus::succeeded);
  EXPECT_TRUE(same_bits(last_velocities(live), last_velocities(paused.directory)));
}

// Ramps are sampled at step boundaries: a ramp gives the run that the same values given as
// changes at the same steps give, bit for bit (docs/case-file.md, "Schedules").
TEST(CaseRun, ARampEqualsTheSameValuesGivenAsChangesAtItsSamples) {
  Case ramped = short_case();
  ramped.schedule.ramps.push_back(
      {"/boundaries/bottom/inflow_velocity_m_s", 0.0005, {{0.0005, 6.5}, {0.0025, 8.5}}});
  Case stepped = short_case();
  for (int k = 0; k <= 4; ++k) {
    const double t = 0.0005 + 0.0005 * k;
    const double value = ramp_value(ramped.schedule.ramps[0], t);
    stepped.schedule.changes.push_back(
        {step_of_time(t, 5e-5), std::nullopt,
         nlohmann::json{{"boundaries", {{"bottom", {{"inflow_velocity_m_s", value}}}}}}.dump(),
         "test"});
  }
  RunOptions a;
  a.directory = fresh_directory("ramped");
  ASSERT_EQ(run_case(parsed_case(write_case_json(ramped)), a).status, RunStatus::succeeded);
  RunOptions b;
  b.directory = fresh_directory("stepped");
  ASSERT_EQ(run_case(parsed_case(write_case_json(stepped)), b).status, RunStatus::succeeded);
  EXPECT_TRUE(same_bits(last_velocities(a.directory), last_velocities(b.directory)));
  RunOptions plain;
  plain.directory = fresh_directory("unramped");
  ASSERT_EQ(run_case(short_case(), plain).status, RunStatus::succeeded);
  EXPECT_FALSE(same_bits(last_velocities(a.directory), last_velocities(plain.directory)));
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
