// The time-mean sums (sim/diagnostics/time_mean.cpp) keep bounded memory: past max_blocks they
// merge neighbouring blocks in pairs and double the block length, and the means over the merged
// blocks are the means over the same samples to round-off (a merge only regroups sums), with
// block b holding (b B, (b + 1) B] of the new length B; and the block length goes into the
// checkpoint with the sums, so a run resumed after a merge continues bit for bit.

#include "sim/diagnostics/time_mean.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <span>
#include <utility>

#include "sim/core/binary_archive.hpp"

#include "tests/support/scene.hpp"

namespace riser {
namespace {

TEST(TimeMeanFields, MergingBlocksKeepsMemoryBoundedAndTheMeansUnchanged) {
  // The reference riser for 40 steps of 5e-5 s, one sample per step, in blocks of 2 steps: 20
  // blocks unmerged; with at most 4 kept, three merges leave 3 blocks of 16 steps.
  Simulation sim(test::preset_case("inelastic"));
  const double dt = sim.spec().time.dt_s;
  TimeMeanFields unbounded(sim, 2 * dt, 1000);
  TimeMeanFields bounded(sim, 2 * dt, 4);
  unbounded.sample(sim);
  bounded.sample(sim);
  for (int k = 0; k < 40; ++k) {
    sim.step();
    unbounded.sample(sim);
    bounded.sample(sim);
    ASSERT_LE(bounded.block_count(), 4U);
  }
  EXPECT_EQ(unbounded.block_count(), 20U);
  EXPECT_EQ(bounded.block_count(), 3U);
  EXPECT_DOUBLE_EQ(bounded.block_s(), 16 * dt);
  EXPECT_EQ(bounded.block_samples(0), 17);  // t = 0 and steps 1 to 16
  EXPECT_EQ(bounded.block_samples(2), 8);   // steps 33 to 40
  EXPECT_DOUBLE_EQ(bounded.block_start_s(1), 16 * dt);
  const TimeMeans a = unbounded.means_from(0.0);
  const TimeMeans b = bounded.means_from(0.0);
  EXPECT_EQ(a.samples, 41U);
  EXPECT_EQ(b.samples, a.samples);
  ASSERT_EQ(a.fields.size(), b.fields.size());
  for (std::size_t f = 0; f < a.fields.size(); ++f) {
    ASSERT_EQ(a.fields[f].mean.size(), b.fields[f].mean.size());
    for (std::size_t v = 0; v < a.fields[f].mean.size(); ++v) {
      const double scale = 1.0 + std::abs(a.fields[f].mean[v]);
      ASSERT_NEAR(b.fields[f].mean[v], a.fields[f].mean[v], 1e-13 * scale)
          << a.fields[f].name << " at " << v;
    }
  }
  // A mean from a time inside a merged block starts at the next block boundary.
  EXPECT_DOUBLE_EQ(bounded.means_from(5 * dt).from_s, 16 * dt);
  EXPECT_EQ(bounded.means_from(5 * dt).samples, 24U);
}

TEST(TimeMeanFields, AResumeAfterAMergeContinuesBitForBit) {
  // Saved after two merges (blocks of 8 steps) and read into fresh sums, the run goes on to
  // merge once more exactly as the uninterrupted one: the block length is in the checkpoint.
  Simulation sim(test::preset_case("inelastic"));
  const double dt = sim.spec().time.dt_s;
  TimeMeanFields straight(sim, 2 * dt, 4);
  straight.sample(sim);
  for (int k = 0; k < 20; ++k) {
    sim.step();
    straight.sample(sim);
  }
  ASSERT_DOUBLE_EQ(straight.block_s(), 8 * dt);
  BinaryWriter out;
  TimeMeanFields::transfer(out, std::as_const(straight));
  TimeMeanFields resumed(sim, 2 * dt, 4);
  BinaryReader in(std::span<const std::byte>(out.bytes()));
  TimeMeanFields::transfer(in, resumed);
  ASSERT_TRUE(in.at_end());
  for (int k = 0; k < 20; ++k) {
    sim.step();
    straight.sample(sim);
    resumed.sample(sim);
  }
  EXPECT_DOUBLE_EQ(resumed.block_s(), 16 * dt);
  ASSERT_EQ(resumed.block_count(), straight.block_count());
  for (std::size_t b = 0; b < straight.block_count(); ++b) {
    EXPECT_EQ(resumed.block_samples(b), straight.block_samples(b));
    for (std::size_t c = 0; c < straight.cells(); c += 97)
      EXPECT_EQ(resumed.block_mean(b, MeanQuantity::pressure, c),
                straight.block_mean(b, MeanQuantity::pressure, c));
  }
}

}  // namespace
}  // namespace riser
