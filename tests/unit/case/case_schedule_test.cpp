// A case's schedule (sim/case/case_schedule.cpp): its checks name the pointer of every bad change
// or ramp, a ramp's value is the straight line between its points, the case in force at a step
// takes the changes and ramp samples due by then, and a checkpoint's case is continued by the
// same case with changes appended only.

#include "sim/case/case_schedule.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "sim/case/case_json.hpp"
#include "tests/support/scene.hpp"

namespace riser {
namespace {

// The inelastic preset (bottom inflow 6.5 m/s, feed 5500 particles/s) ending at 0.01 s, with
// `schedule` as its schedule.
CaseParseResult with_schedule(const std::string& schedule) {
  Case base = test::preset_case("inelastic", R"({"time": {"end_s": 0.01}})");
  return parse_case(merge_patch(write_case_json(base), R"({"schedule": )" + schedule + "}"));
}

std::set<std::string> pointers_of(const CaseParseResult& result) {
  std::set<std::string> pointers;
  for (const CaseError& error : result.errors)
    pointers.insert(error.pointer);
  return pointers;
}

TEST(CaseSchedule, AValidScheduleReadsAndWritesBack) {
  const CaseParseResult parsed = with_schedule(R"({
      "changes": [{"step": 20, "patch": {"feed": {"particles_per_s": 900}}, "origin": "me"}],
      "ramps": [{"member": "/boundaries/bottom/inflow_velocity_m_s", "every_s": 0.001,
                 "points": [{"time_s": 0.0, "value": 6.0}, {"time_s": 0.004, "value": 8.0}]}]})");
  ASSERT_TRUE(parsed.ok()) << parsed.errors.front().to_string();
  ASSERT_EQ(parsed.value->schedule.changes.size(), 1u);
  EXPECT_EQ(parsed.value->schedule.changes[0].step, 20);
  EXPECT_EQ(parsed.value->schedule.changes[0].patch_json, R"({"feed":{"particles_per_s":900}})");
  const CaseParseResult again = parse_case(write_case_json(*parsed.value));
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(write_case_json(*again.value), write_case_json(*parsed.value));
}

TEST(CaseSchedule, EveryBadChangeIsNamedByItsPointer) {
  const CaseParseResult parsed = with_schedule(R"({"changes": [
      {"step": 30, "patch": {"seed": 4}},
      {"step": 10, "patch": {"feed": {"particles_per_s": -1}}},
      {"step": 40, "patch": {"boundaries": {"bottom": {"inflow_velocity_m_s": 7}}}}],
      "ramps": [{"member": "/boundaries/bottom/inflow_velocity_m_s",
                 "points": [{"time_s": 0.0, "value": 6.0}]}]})");
  EXPECT_EQ(
      pointers_of(parsed),
      (std::set<std::string>{"/schedule/changes/0/patch/seed", "/schedule/changes/1/step",
                             "/schedule/changes/1/patch/feed/particles_per_s",
                             "/schedule/changes/2/patch/boundaries/bottom/inflow_velocity_m_s"}));
}

TEST(CaseSchedule, EveryBadRampIsNamedByItsPointer) {
  const CaseParseResult parsed = with_schedule(R"({"ramps": [
      {"member": "/seed", "points": [{"time_s": 0.0, "value": 1}]},
      {"member": "/feed/particles_per_s", "every_s": 1e-6,
       "points": [{"time_s": 0.002, "value": 100}, {"time_s": 0.001, "value": -5}]},
      {"member": "/feed/particles_per_s", "points": [{"time_s": 0.0, "value": 1}]},
      {"member": "not a pointer", "points": [{"time_s": 0.0, "value": 1}]}]})");
  EXPECT_EQ(pointers_of(parsed),
            (std::set<std::string>{"/schedule/ramps/0/member", "/schedule/ramps/1/every_s",
                                   "/schedule/ramps/1/points/1/time_s",
                                   "/schedule/ramps/1/points/1/value", "/schedule/ramps/2/member",
                                   "/schedule/ramps/3/member"}));
}

TEST(CaseSchedule, ARampIsTheStraightLineBetweenItsPointsAndFlatOutside) {
  const Ramp ramp{"/time/end_s", 0.1, {{1.0, 2.0}, {3.0, 6.0}, {4.0, 6.0}}};
  EXPECT_DOUBLE_EQ(ramp_value(ramp, 0.0), 2.0);
  EXPECT_DOUBLE_EQ(ramp_value(ramp, 2.0), 4.0);
  EXPECT_DOUBLE_EQ(ramp_value(ramp, 3.5), 6.0);
  EXPECT_DOUBLE_EQ(ramp_value(ramp, 9.0), 6.0);
}

TEST(CaseSchedule, TheCaseInForceTakesTheChangesAndSamplesDueByThen) {
  const CaseParseResult parsed = with_schedule(R"({
      "changes": [{"step": 20, "patch": {"feed": {"particles_per_s": 900}}}],
      "ramps": [{"member": "/boundaries/bottom/inflow_velocity_m_s", "every_s": 0.001,
                 "points": [{"time_s": 0.001, "value": 6.0}, {"time_s": 0.0035, "value": 8.5}]}]})");
  ASSERT_TRUE(parsed.ok()) << parsed.errors.front().to_string();
  const Case& c = *parsed.value;  // dt 5e-5: samples at steps 20, 40, 60 and 70
  const Case before = case_in_force(c, 0, 19);
  EXPECT_EQ(before.boundaries.bottom.inflow_velocity_m_s, c.boundaries.bottom.inflow_velocity_m_s);
  EXPECT_EQ(before.feed->particles_per_s, c.feed->particles_per_s);
  const Case at_20 = case_in_force(c, 1, 20);
  EXPECT_EQ(at_20.feed->particles_per_s, 900.0);
  EXPECT_EQ(at_20.boundaries.bottom.inflow_velocity_m_s, 6.0);
  EXPECT_DOUBLE_EQ(*case_in_force(c, 1, 59).boundaries.bottom.inflow_velocity_m_s, 7.0);
  EXPECT_DOUBLE_EQ(*case_in_force(c, 1, 60).boundaries.bottom.inflow_velocity_m_s, 8.0);
  EXPECT_DOUBLE_EQ(*case_in_force(c, 1, 70).boundaries.bottom.inflow_velocity_m_s, 8.5);
  EXPECT_EQ(case_in_force(c, 1, 70).schedule.ramps.size(), 1u);
  std::set<std::int64_t> due;
  for (std::int64_t step = 0; step < 200; ++step)
    if (ramp_sample_due(c, step)) due.insert(step);
  EXPECT_EQ(due, (std::set<std::int64_t>{20, 40, 60, 70}));
}

TEST(CaseSchedule, ACheckpointsCaseIsContinuedByTheSameCaseWithChangesAppendedOnly) {
  Case c = test::preset_case("inelastic", R"({"time": {"end_s": 0.01}})");
  c.schedule.changes.push_back({10, 0.0005, R"({"time":{"end_s":0.02}})", "a"});
  Case longer = c;
  longer.schedule.changes.push_back({30, std::nullopt, R"({"time":{"end_s":0.03}})", "b"});
  Case other = c;
  other.seed = 99;
  Case rewritten = longer;
  rewritten.schedule.changes[0].step = 11;
  EXPECT_TRUE(continues_case(write_case_json(c), write_case_json(c)));
  EXPECT_TRUE(continues_case(write_case_json(c), write_case_json(longer)));
  EXPECT_FALSE(continues_case(write_case_json(longer), write_case_json(c)));
  EXPECT_FALSE(continues_case(write_case_json(c), write_case_json(other)));
  EXPECT_FALSE(continues_case(write_case_json(c), write_case_json(rewritten)));
}

}  // namespace
}  // namespace riser
