// The solids feed (sim/particles/solids_feed.cpp), through Simulation.

#include "sim/particles/solids_feed.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/core/simulation_error.hpp"
#include "tests/support/scene.hpp"

namespace riser {
namespace {

// A paper riser without gas or initial particles, fed as `feed_patch` says, with `extra`
// members.
Case gas_free_riser(const std::string& preset, const std::string& feed_patch,
                    const std::string& extra = "") {
  return test::preset_case(preset, R"({"initial_particles": null, )" + extra +
                                       R"("coupling": {"mode": "none"}, "gas": "none",
                                       "boundaries": {"bottom": {"kind": "wall",
                                       "inflow_velocity_m_s": null, "particles": null},
                                       "top": {"kind": "outlet"}}, "feed": )" +
                                       feed_patch + "}");
}

// The reference riser without initial particles or collisions, so that the feed alone counts.
Case feed_case(const std::string& feed_patch) {
  return gas_free_riser("binary_size_density", feed_patch, R"("collisions": {"enabled": false},)");
}

TEST(SolidsFeed, FeedsItsRateAndItsFractions) {
  Simulation scene(feed_case(R"({"particles_per_s": 5500, "mass_rate_kg_s_per_m": null})"));
  for (int k = 0; k < 2000; ++k)
    scene.step();  // 0.1 s
  const auto& fed = scene.tally().fed;
  EXPECT_EQ(fed[0] + fed[1], 550);  // exact: the carry keeps the fractional remainder
  // Half of each by number: binomial standard deviation sqrt(550 / 4) = 11.7; allow 4 of them.
  EXPECT_NEAR(static_cast<double>(fed[0]), 275.0, 47.0);
}

TEST(SolidsFeed, MassRateFeedsTheEquivalentCount) {
  // 0.0667 kg/(s m) over 0.07 m of the half-half mixture (mean mass 8.487e-7 kg): 5500 per s.
  Simulation scene(
      feed_case(R"({"mass_rate_kg_s_per_m": 0.066682641567, "particles_per_s": null})"));
  for (int k = 0; k < 2000; ++k)
    scene.step();
  EXPECT_NEAR(static_cast<double>(scene.tally().fed[0] + scene.tally().fed[1]), 550.0, 1.0);
}

TEST(SolidsFeed, FedParticlesEnterThroughTheOpeningWithoutOverlap) {
  Case c = test::preset_case("inelastic", R"({"initial_particles": null,
      "feed": {"from_m": 0.02, "to_m": 0.05}})");
  Simulation scene(c);
  for (int k = 0; k < 20; ++k)
    scene.step();
  const ParticleStore& s = scene.particles();
  ASSERT_GT(s.size(), 0U);
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_EQ(s.origin[i], ParticleOrigin::fed);
    EXPECT_GE(s.position[i].x, 0.02);
    EXPECT_LE(s.position[i].x, 0.05);
    EXPECT_LT(s.position[i].y, 0.01);
  }
  EXPECT_EQ(test::count_overlaps(scene), 0U);
}

TEST(SolidsFeed, BlockedParticlesWaitOrAreDroppedOrFail) {
  // Without gas, fed particles rise a little, fall back and pile up over a 2 mm opening, which
  // then has no room left: 1200 per second over 0.2 s is 240 particles due.
  const std::string blocked = R"({"particles_per_s": 1200, "from_m": 0.03, "to_m": 0.032,
      "velocity_m_s": [0, 0.5], "velocity_disturbance_m_s": 0, "when_blocked": ")";
  {
    Simulation scene(gas_free_riser("inelastic", blocked + R"(defer"})"));
    FeedReport last;
    for (int k = 0; k < 4000; ++k)
      last = scene.step().feed;
    EXPECT_GT(last.backlog, 0);
    EXPECT_EQ(scene.tally().dropped, 0);
  }
  {
    Simulation scene(gas_free_riser("inelastic", blocked + R"(drop"})"));
    for (int k = 0; k < 4000; ++k)
      scene.step();
    EXPECT_GT(scene.tally().dropped, 0);
    EXPECT_EQ(scene.tally().fed[0] + scene.tally().dropped, 240);
  }
  {
    Simulation scene(gas_free_riser("inelastic", blocked + R"(fail"})"));
    EXPECT_THROW(
        {
          for (int k = 0; k < 4000; ++k)
            scene.step();
        },
        SimulationError);
  }
}

}  // namespace
}  // namespace riser
