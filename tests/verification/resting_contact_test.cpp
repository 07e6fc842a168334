// Verification of the hard cases of the event-driven method (docs/design.md section 2.3): beds and
// columns at rest under gravity, where inelastic collapse would need infinitely many
// collisions. With the default remedy (the TC model) they must settle: no hang (the runaway
// guard would stop the run), no overlap after any step, bounded collisions per step, and kinetic
// energy down to the rest level of the gravity kick, N m (g dt)^2 / 2: a particle at rest gains
// g dt every step and loses it at its next contact (within a factor of 3, for the phase of the
// kick at which the energy is read). The plastic rough bed, where the TC model alone runs into
// the guard, settles with sleeping particles and contact groups (collisions.sleep).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tests/support/scene.hpp"

namespace riser {
namespace {

double rest_level(const Simulation& scene) {
  const ParticleStore& s = scene.particles();
  const double kick = std::fabs(scene.model().gravity_m_s2.y) * scene.dt();
  double level = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i)
    level += 0.5 * s.mass_of(i) * kick * kick;
  return level;
}

struct SettleResult {
  double largest_energy;
  double final_energy;
  double rest_level;
  std::int64_t most_collisions_in_a_step;
  std::size_t overlaps;
};

// Steps for `duration_s`; the overlaps are counted every `overlap_check_interval` steps and after
// the last. A collision the sequence misses leaves its pair overlapping until the two have passed
// through each other, d / |v_rel|: 7 ms at 0.1 m/s, longer as the bed comes to rest, so a
// sparser check still sees such an error once the bed is dense; a miss while the particles
// still fall fast may pass unseen between two checks.
SettleResult settle(Simulation& scene, double duration_s = 2.0,
                    std::int64_t overlap_check_interval = 1) {
  SettleResult result{0.0, 0.0, rest_level(scene), 0, 0};
  const auto steps = static_cast<std::int64_t>(std::llround(duration_s / scene.dt()));
  for (std::int64_t k = 0; k < steps; ++k) {
    const StepReport report = scene.step();
    result.most_collisions_in_a_step =
        std::max(result.most_collisions_in_a_step,
                 report.sequence.pair_collisions + report.sequence.wall_collisions);
    if ((k + 1) % overlap_check_interval == 0 || k + 1 == steps)
      result.overlaps += test::count_overlaps(scene);
    result.largest_energy =
        std::max(result.largest_energy, test::kinetic_energy(scene.particles()));
  }
  result.final_energy = test::kinetic_energy(scene.particles());
  return result;
}

// The preset runs 2 s. Its bed has settled by 0.2 s (kinetic energy from 8e-5 J at 0.06 s to
// 2.5e-9 J, a twentieth of the rest level) and then holds there, at about 70 000 collisions per
// step, unchanged to 2 s (`riser run preset:resting_bed`, its series.csv). Half a second is
// the settling and 300 steps at rest: the same checks at a quarter of the cost.
TEST(RestingContact, BedOf2000SettlesOnTheFloorAndStaysAtRest) {
  Simulation scene(test::preset_case("resting_bed"));
  ASSERT_EQ(scene.particles().size(), 2000U);
  const SettleResult result = settle(scene, 0.5, 10);
  EXPECT_EQ(result.overlaps, 0U);
  EXPECT_LT(result.final_energy, 3.0 * result.rest_level);
  EXPECT_LT(result.final_energy, 1e-3 * result.largest_energy);
  // Measured: 0.9e5 to 1.6e5 collisions in the worst step (45 to 80 per particle) as the code
  // evolved; the bound is 6 times the larger.
  EXPECT_LT(result.most_collisions_in_a_step, 1'000'000);
  RecordProperty("most_collisions_in_a_step", std::to_string(result.most_collisions_in_a_step));
}

void expect_stacked_column_at_rest(Simulation& scene) {
  const SettleResult result = settle(scene);
  EXPECT_EQ(result.overlaps, 0U);
  EXPECT_LT(result.final_energy, 3.0 * result.rest_level);
  EXPECT_LT(result.final_energy, 1e-3 * result.largest_energy);
  // Ten 1 mm beads on one vertical line end stacked: centres at (2k + 1) R, to within the
  // kick's displacement g dt^2.
  const ParticleStore& s = scene.particles();
  std::vector<double> heights(s.position.size());
  for (std::size_t i = 0; i < s.size(); ++i)
    heights[i] = s.position[i].y;
  std::sort(heights.begin(), heights.end());
  for (std::size_t k = 0; k < heights.size(); ++k) {
    EXPECT_NEAR(heights[k], (2.0 * static_cast<double>(k) + 1.0) * 5e-4, 1e-6) << k;
  }
}

TEST(RestingContact, ColumnWithRestitutionHalfComesToRestStacked) {
  Simulation scene(test::preset_case("bouncing_column"));
  expect_stacked_column_at_rest(scene);
}

TEST(RestingContact, PlasticRoughColumnComesToRestStacked) {
  // e = 0 and mu = 1 for particle and wall contacts: the extreme of dissipation.
  Simulation scene(test::preset_case("bouncing_column", R"({"collisions": {
      "particle_particle": {"restitution": 0.0, "friction": 1.0},
      "particle_wall": {"restitution": 0.0, "friction": 1.0}}})"));
  expect_stacked_column_at_rest(scene);
}

// The hard case: a bed of plastic rough particles (e = 0, mu = 1). With the TC model alone,
// touching neighbours against a wall form cages whose collisions come faster than the contact
// duration, so they stay elastic and rattle without losing energy, and the runaway guard stopped
// the run at t = 0.76 s. With sleeping particles (collisions.sleep: a particle at rest on its
// supports is fixed, of infinite mass, until an impact, the gas or the loss of a support wakes
// it; grains wedged in lasting contact have their impulses solved together) the bed settles:
// the run finishes without the guard, nothing overlaps, most particles sleep, the rest are
// stopped, and the kinetic energy is below the rest level of the gravity kick.
TEST(RestingContact, PlasticRoughBedSettlesAsleep) {
  Simulation scene(test::preset_case("resting_bed", R"({
      "collisions": {"particle_particle": {"restitution": 0.0, "friction": 1.0},
                     "particle_wall": {"restitution": 0.0, "friction": 1.0},
                     "sleep": {"speed_m_s": 0.01, "wake_speed_m_s": 0.05}},
      "initial_particles": {"random_beds": [{"count": 500,
          "region": {"x_min_m": 0, "x_max_m": 0.07, "y_min_m": 0, "y_max_m": 0.02}}]}})"));
  std::size_t overlaps = 0;
  std::int64_t collisions = 0;
  std::int64_t sleep_collisions = 0;
  std::int64_t last_step_collisions = 0;
  while (!scene.finished()) {
    const StepReport report = scene.step();
    overlaps += test::count_overlaps(scene);
    last_step_collisions = report.sequence.pair_collisions + report.sequence.wall_collisions;
    collisions += last_step_collisions;
    sleep_collisions += report.sequence.sleep_collisions;
  }
  EXPECT_EQ(overlaps, 0U);
  EXPECT_DOUBLE_EQ(scene.time(), 2.0);
  const ParticleStore& s = scene.particles();
  const auto asleep = std::count(s.asleep.begin(), s.asleep.end(), 1);
  // Measured: 426 of 500 asleep; the others rest stopped on awake neighbours, each step's kick
  // costing them a collision (74 in the last step).
  EXPECT_GE(asleep, 375) << "of 500";
  EXPECT_LT(test::kinetic_energy(s), 0.1 * rest_level(scene));
  EXPECT_LT(last_step_collisions, 150) << "a bed at rest costs almost nothing";
  RecordProperty(
      "sleeper_collision_fraction",
      std::to_string(static_cast<double>(sleep_collisions) / static_cast<double>(collisions)));
}

// The preset's bed (e = 0.9, mu = 0.3) with sleeping particles settles as it does without them,
// and at rest it costs a few collisions per step instead of about 70 000.
TEST(RestingContact, BedOf2000SettlesAsleepAtAFractionOfTheCollisions) {
  Simulation scene(test::preset_case("resting_bed", R"({"collisions": {
      "sleep": {"speed_m_s": 0.01, "wake_speed_m_s": 0.05}}})"));
  const SettleResult result = settle(scene, 0.5, 10);
  EXPECT_EQ(result.overlaps, 0U);
  EXPECT_LT(result.final_energy, 3.0 * result.rest_level);
  EXPECT_LT(result.final_energy, 1e-3 * result.largest_energy);
  const StepReport report = scene.step();
  // Measured (seeds 3 and 4): 353 collisions and 1649 sleepers in the last step.
  EXPECT_LT(report.sequence.pair_collisions + report.sequence.wall_collisions, 700)
      << "a hundredth of the awake bed's";
  EXPECT_GE(report.sequence.sleeping, 1500);
}

}  // namespace
}  // namespace riser
