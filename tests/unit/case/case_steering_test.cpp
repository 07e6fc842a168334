// The steering contract (sim/case/case_steering.cpp): the members the schema marks x-steerable
// are the ones docs/case-file.md lists, and a change between two resolved cases is refused at
// the pointer of every member it changes outside them.

#include "sim/case/case_steering.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>

#include "sim/case/case_json.hpp"
#include "tests/support/scene.hpp"

namespace riser {
namespace {

std::string resolved(std::string_view preset, std::string_view patch = "{}") {
  return write_case_json(test::preset_case(preset, patch));
}

std::set<std::string> pointers_of(const std::vector<CaseError>& errors) {
  std::set<std::string> pointers;
  for (const CaseError& error : errors)
    pointers.insert(error.pointer);
  return pointers;
}

TEST(CaseSteering, TheSteerableMembersAreTheDocumentedOnes) {
  std::set<std::string> expected = {"/feed/particles_per_s",
                                    "/feed/mass_rate_kg_s_per_m",
                                    "/feed/velocity_m_s",
                                    "/solids_return/delay_s",
                                    "/time/end_s",
                                    "/output/snapshot_interval_s",
                                    "/output/checkpoint_interval_s"};
  for (const char* side : {"left", "right", "bottom", "top"}) {
    expected.insert(std::string("/boundaries/") + side + "/inflow_velocity_m_s");
    expected.insert(std::string("/boundaries/") + side + "/inflow_profile");
  }
  const std::vector<std::string>& found = steerable_pointers();
  EXPECT_EQ(std::set<std::string>(found.begin(), found.end()), expected);
  EXPECT_EQ(found.size(), expected.size()) << "each pointer once";
}

TEST(CaseSteering, WithinASteerableMemberIsSteerableAndAPrefixOfANameIsNot) {
  EXPECT_TRUE(is_steerable("/time/end_s"));
  EXPECT_TRUE(is_steerable("/feed/velocity_m_s/1"));
  EXPECT_TRUE(is_steerable("/boundaries/bottom/inflow_profile/3/inflow_velocity_m_s"));
  EXPECT_FALSE(is_steerable("/time/end_s_later"));
  EXPECT_FALSE(is_steerable("/time"));
  EXPECT_FALSE(is_steerable("/time/dt_s"));
  EXPECT_FALSE(is_steerable("/boundaries/bottom/kind"));
  EXPECT_FALSE(is_steerable(""));
}

TEST(CaseSteering, TheGasTheFeedAndTheEndTimeMayChange) {
  const std::string current = resolved("inelastic");
  const std::string next =
      resolved("inelastic",
               R"({"boundaries": {"bottom": {"inflow_velocity_m_s": 4.0}}, "time": {"end_s": 2.5},
          "feed": {"particles_per_s": null, "mass_rate_kg_s_per_m": 0.5,
                   "velocity_m_s": [0.0, 1.5]},
          "output": {"snapshot_interval_s": 0.05}})");
  ASSERT_NE(current, next);
  EXPECT_TRUE(unsteerable_changes(current, next).empty());
}

TEST(CaseSteering, EveryOtherChangeIsNamedByItsPointer) {
  const std::string current = resolved("inelastic");
  const std::string next =
      resolved("inelastic", R"({"collisions": {"particle_particle": {"restitution": 0.5}},
                       "gas": {"grid": {"nx": 11}}, "time": {"end_s": 2.5}, "seed": 7})");
  const std::set<std::string> refused = pointers_of(unsteerable_changes(current, next));
  EXPECT_TRUE(refused.contains("/collisions/particle_particle/restitution"));
  EXPECT_TRUE(refused.contains("/gas/grid/nx"));
  EXPECT_TRUE(refused.contains("/seed"));
  EXPECT_FALSE(refused.contains("/time/end_s")) << "steerable beside the others";
  for (const CaseError& error : unsteerable_changes(current, next))
    EXPECT_NE(error.message.find("x-steerable"), std::string::npos) << error.to_string();
}

TEST(CaseSteering, AFeedOrAReturnLegCannotBeAddedOrTakenAway) {
  const std::string open = resolved("inelastic");
  const std::set<std::string> no_feed =
      pointers_of(unsteerable_changes(open, resolved("inelastic", R"({"feed": null})")));
  EXPECT_EQ(no_feed, std::set<std::string>{"/feed"});
  const std::string closed = resolved("closed_loop");
  EXPECT_TRUE(
      unsteerable_changes(closed, resolved("closed_loop", R"({"solids_return": {"delay_s": 0.2}})"))
          .empty());
  EXPECT_THROW(unsteerable_changes(closed, "{"), std::invalid_argument);
}

}  // namespace
}  // namespace riser
