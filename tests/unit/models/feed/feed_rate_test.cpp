// Feed-rate conversion (sim/models/feed/feed_rate.hpp) and the arithmetic behind the paper
// presets' feed, documented in configs/README.md.

#include "sim/models/feed/feed_rate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace riser {
namespace {

TEST(SphereMass, IsDensityTimesVolume) {
  // m = rho pi d^3 / 6; 0.7 mm sand of Table 1: 4.7592e-7 kg.
  EXPECT_NEAR(sphere_mass(7e-4, 2650.0), 2650.0 * std::numbers::pi * 3.43e-10 / 6.0, 1e-20);
  EXPECT_NEAR(sphere_mass(7e-4, 2650.0), 4.7592e-7, 1e-11);
}

TEST(FeedParticlesPerSecond, IsMassRateTimesOpeningOverParticleMass) {
  EXPECT_DOUBLE_EQ(feed_particles_per_s(2.0, 0.5, 0.25), 4.0);
}

TEST(FeedParticlesPerSecond, PaperLoadingInASlabFeedsTensOfParticles) {
  // Table 1: loading 0.1 kg/kg at 6.5 m/s of gas at 0.32 kg/m^3 is a solids flux of
  // 0.208 kg/(m^2 s); in a slab one diameter deep that is 0.208 * 7e-4 kg/(s m), which over the
  // 7 cm inlet feeds about 21 sand particles per second (docs/design.md section 2.8).
  const double flux_kg_m2_s = 0.1 * 0.32 * 6.5;
  const double rate = feed_particles_per_s(flux_kg_m2_s * 7e-4, 0.07, sphere_mass(7e-4, 2650.0));
  EXPECT_NEAR(rate, 21.4, 0.1);
}

TEST(SphereMassPerDepth, IsTheSphereOverTheSlabItStandsFor) {
  // m / d = rho pi d^2 / 6: 6.7989e-4 kg/m for the 0.7 mm sand of Table 1.
  EXPECT_DOUBLE_EQ(sphere_mass_per_depth(7e-4, 2650.0), sphere_mass(7e-4, 2650.0) / 7e-4);
  EXPECT_NEAR(sphere_mass_per_depth(7e-4, 2650.0), 6.7989e-4, 1e-8);
}

TEST(InventoryParticleCount, RoundsToTheNearestWholeParticle) {
  EXPECT_EQ(inventory_particle_count(10.0, 2.0), 5);
  EXPECT_EQ(inventory_particle_count(10.9, 2.0), 5);  // 5.45
  EXPECT_EQ(inventory_particle_count(11.1, 2.0), 6);  // 5.55
  EXPECT_EQ(inventory_particle_count(0.9, 2.0), 0);   // less than half a particle: none
}

}  // namespace
}  // namespace riser
