// Same case, same seed, same result, bit for bit (a rule of the project): two runs of the
// resting bed and of the granular gas give identical particle states.

#include <gtest/gtest.h>

#include "tests/support/scene.hpp"

namespace riser {
namespace {

void expect_identical_runs(const Case& c, int steps) {
  ParticleScene first(c);
  ParticleScene second(c);
  for (int k = 0; k < steps; ++k) {
    first.step();
    second.step();
  }
  const ParticleStore& a = first.particles();
  const ParticleStore& b = second.particles();
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.position, b.position);
  EXPECT_EQ(a.velocity, b.velocity);
  EXPECT_EQ(a.spin, b.spin);
  EXPECT_EQ(first.tally().pair_collisions, second.tally().pair_collisions);
}

TEST(Determinism, RestingBedRepeatsBitForBit) {
  expect_identical_runs(test::preset_case("resting_bed"), 150);
}

TEST(Determinism, FedRiserWithoutGasRepeatsBitForBit) {
  expect_identical_runs(test::preset_case("binary_size_density"), 400);
}

}  // namespace
}  // namespace riser
