// Verification of the hard cases of the event-driven method (DESIGN.md section 2): beds and
// columns at rest under gravity, where inelastic collapse would need infinitely many
// collisions. With the default remedy (the TC model) they must settle: no hang (the runaway
// guard would stop the run), no overlap after any step, bounded collisions per step, and kinetic
// energy down to the rest level of the gravity kick, N m (g dt)^2 / 2: a particle at rest gains
// g dt every step and loses it at its next contact.

#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/scene.hpp"

namespace riser {
namespace {

double rest_level(const ParticleScene& scene) {
  const ParticleStore& s = scene.particles();
  const double kick = std::fabs(scene.model().gravity_m_s2.y) * scene.dt();
  double level = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) level += 0.5 * s.mass_of(i) * kick * kick;
  return level;
}

struct SettleResult {
  double final_energy;
  double rest_level;
  std::int64_t most_collisions_in_a_step;
  std::size_t overlaps;
};

SettleResult settle(ParticleScene& scene) {
  SettleResult result{0.0, rest_level(scene), 0, 0};
  const auto steps = static_cast<std::int64_t>(std::llround(2.0 / scene.dt()));
  for (std::int64_t k = 0; k < steps; ++k) {
    const ParticleStepReport report = scene.step();
    result.most_collisions_in_a_step =
        std::max(result.most_collisions_in_a_step,
                 report.sequence.pair_collisions + report.sequence.wall_collisions);
    result.overlaps += test::count_overlaps(scene);
  }
  result.final_energy = test::kinetic_energy(scene.particles());
  return result;
}

TEST(RestingContact, BedOf2000SettlesOnTheFloorIn2Seconds) {
  ParticleScene scene(test::preset_case("resting_bed"));
  ASSERT_EQ(scene.particles().size(), 2000U);
  const SettleResult result = settle(scene);
  EXPECT_EQ(result.overlaps, 0U);
  EXPECT_LT(result.final_energy, result.rest_level);
  // Measured: about 9e4 collisions in the worst step (45 per particle); the bound is 10x that.
  EXPECT_LT(result.most_collisions_in_a_step, 1'000'000);
  RecordProperty("most_collisions_in_a_step", std::to_string(result.most_collisions_in_a_step));
}

TEST(RestingContact, ColumnWithRestitutionHalfComesToRestStacked) {
  ParticleScene scene(test::preset_case("bouncing_column"));
  const SettleResult result = settle(scene);
  EXPECT_EQ(result.overlaps, 0U);
  EXPECT_LT(result.final_energy, result.rest_level);
  // Ten 1 mm beads on one vertical line end stacked: centres at (2k + 1) R, to within the
  // kick's displacement g dt^2.
  const ParticleStore& s = scene.particles();
  std::vector<double> heights(s.position.size());
  for (std::size_t i = 0; i < s.size(); ++i) heights[i] = s.position[i].y;
  std::sort(heights.begin(), heights.end());
  for (std::size_t k = 0; k < heights.size(); ++k) {
    EXPECT_NEAR(heights[k], (2.0 * static_cast<double>(k) + 1.0) * 5e-4, 1e-6) << k;
  }
}

TEST(RestingContact, PlasticRoughParticlesSettle) {
  // e = 0 and mu = 1 for particle and wall contacts: the extreme of dissipation.
  ParticleScene scene(test::preset_case("resting_bed", R"({
      "collisions": {"particle_particle": {"restitution": 0.0, "friction": 1.0},
                     "particle_wall": {"restitution": 0.0, "friction": 1.0}},
      "initial_particles": {"random_beds": [{"count": 500,
          "region": {"x_min_m": 0, "x_max_m": 0.07, "y_min_m": 0, "y_max_m": 0.02}}]}})"));
  const SettleResult result = settle(scene);
  EXPECT_EQ(result.overlaps, 0U);
  EXPECT_LT(result.final_energy, result.rest_level);
}

}  // namespace
}  // namespace riser
