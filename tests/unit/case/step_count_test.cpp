// step_count (sim/case/step_count.cpp), the one count of a run's steps that the simulation, its
// progress, the validation's step limit and the benchmarks share. Exact halves
// (dt a power of two) round down, so a run ends within half a step of end_s; round-off in
// end_s / dt_s does not move the count off the intended whole number.

#include "sim/case/step_count.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "sim/case/case_json.hpp"
#include "tests/support/case_text.hpp"

namespace riser {
namespace {

TEST(StepCount, NearestWholeNumberWithHalvesRoundedDown) {
  const struct {
    double end_s, dt_s;
    std::int64_t steps;
  } cases[] = {{0.25, 0.25, 1}, {0.5625, 0.25, 2}, {0.625, 0.25, 2},  {0.6875, 0.25, 3},
               {0.75, 0.25, 3}, {0.875, 0.25, 3},  {0.9375, 0.25, 4}, {1.2, 5e-5, 24000},
               {0.3, 0.1, 3},   {0.7, 0.1, 7}};
  for (const auto& c : cases) {
    EXPECT_EQ(step_count(Time{c.dt_s, c.end_s}), c.steps) << c.end_s << " / " << c.dt_s;
    EXPECT_EQ(step_count_as_double(Time{c.dt_s, c.end_s}), static_cast<double>(c.steps));
  }
}

TEST(StepCount, TheValidationsStepLimitCountsAsTheRunDoes) {
  // 4.5 steps are 4: within a limit of 4; 4.75 are 5: beyond it. (The limit used to count 4.5
  // as 5 while the run took 4.) dt is a power of two, so that the halves are exact.
  CaseLimits limits;
  limits.max_steps = 4;
  constexpr double dt = 1.0 / 16384.0;
  const auto errors_for = [&](double steps) {
    const nlohmann::json patch = {{"time", {{"dt_s", dt}, {"end_s", steps * dt}}}};
    return parse_case(test::patched_case(patch.dump()), limits).errors;
  };
  EXPECT_TRUE(errors_for(4.5).empty());
  const auto refused = errors_for(4.75);
  ASSERT_EQ(refused.size(), 1u);
  EXPECT_EQ(refused.front().pointer, "/time/dt_s");
  EXPECT_NE(refused.front().message.find("5 steps"), std::string::npos) << refused.front().message;
}

}  // namespace
}  // namespace riser
