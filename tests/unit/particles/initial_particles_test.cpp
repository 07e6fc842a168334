// Placement of the particles of t = 0 (sim/particles/initial_particles.cpp).

#include "sim/particles/initial_particles.hpp"

#include <gtest/gtest.h>

#include "sim/core/simulation_error.hpp"
#include "sim/models/feed/feed_rate.hpp"
#include "tests/support/scene.hpp"

namespace riser {
namespace {

TEST(InitialParticles, PaperBedHasItsCountInsideItsRegionWithoutOverlap) {
  const Case c = test::preset_case("binary_size_density");
  ParticleStore store;
  place_initial_particles(c, store);
  ASSERT_EQ(store.size(), 748U);
  std::array<int, 2> by_species{};
  for (std::size_t i = 0; i < store.size(); ++i) {
    ++by_species[store.species[i]];
    EXPECT_GE(store.position[i].x - store.radius[i], 0.0);
    EXPECT_LE(store.position[i].x + store.radius[i], 0.07);
    EXPECT_GE(store.position[i].y - store.radius[i], 0.0);
    EXPECT_LE(store.position[i].y + store.radius[i], 0.03);
    EXPECT_LE(std::fabs(store.velocity[i].x), 0.05);  // the disturbance bounds
    EXPECT_EQ(store.origin[i], ParticleOrigin::initial);
  }
  EXPECT_EQ(by_species, (std::array<int, 2>{374, 374}));
  EXPECT_TRUE(find_overlaps(store.position, store.radius, {0.07, 0.378, false, false}).empty());
}

TEST(InitialParticles, ABedGivenAsAMassHoldsThatMassToHalfAParticle) {
  // The paper's binary bed as a mass per metre of depth: 748 particles, half sand (0.7 mm,
  // 2650 kg/m^3) and half alumina (1.2 mm, 1350 kg/m^3), each counted as m / d; the placed sum
  // of m / d is the given mass within half a mean particle.
  const Case counted = test::preset_case("binary_size_density");
  double mean = 0.0;
  for (const Species& s : counted.species)
    mean += 0.5 * sphere_mass_per_depth(s.diameter_m, s.density_kg_m3);
  const double mass = 748.3 * mean;
  const Case weighed = test::preset_case(
      "binary_size_density",
      R"({"initial_particles": {"random_beds": [{"mass_kg_per_m": )" + std::to_string(mass) +
          R"(, "region": {"x_min_m": 0, "x_max_m": 0.07, "y_min_m": 0, "y_max_m": 0.03},
          "number_fractions": {"sand": 0.5, "alumina": 0.5}}]}})");
  ParticleStore store;
  place_initial_particles(weighed, store);
  ASSERT_EQ(store.size(), 748U);
  double placed = 0.0;
  for (std::size_t i = 0; i < store.size(); ++i)
    placed += 1.0 / (store.inverse_mass[i] * 2.0 * store.radius[i]);
  EXPECT_NEAR(placed, mass, 0.5 * mean);
}

TEST(InitialParticles, SameSeedSamePlacesOtherSeedOtherPlaces) {
  const Case c = test::preset_case("inelastic");
  ParticleStore first;
  ParticleStore again;
  place_initial_particles(c, first);
  place_initial_particles(c, again);
  EXPECT_EQ(first.position, again.position);
  EXPECT_EQ(first.velocity, again.velocity);
  ParticleStore other;
  place_initial_particles(test::preset_case("inelastic", R"({"seed": 2})"), other);
  EXPECT_NE(first.position, other.position);
}

TEST(InitialParticles, ExplicitParticlesComeFirstAndBedsAvoidThem) {
  const Case c = test::preset_case("inelastic", R"({"initial_particles": {"particles": [
      {"position_m": [0.035, 0.015], "velocity_m_s": [1, 2], "spin_rad_s": 3, "species": "sand"}]}})");
  ParticleStore store;
  place_initial_particles(c, store);
  ASSERT_EQ(store.size(), 749U);
  EXPECT_EQ(store.position[0], (Vec2{0.035, 0.015}));
  EXPECT_EQ(store.spin[0], 3.0);
  EXPECT_TRUE(find_overlaps(store.position, store.radius, {0.07, 0.378, false, false}).empty());
}

TEST(InitialParticles, ADenseBedPlacesNearTheValidationLimit) {
  // An area fraction of 0.45, near the limit of 0.5 that validation allows.
  const Case c = test::preset_case("resting_bed", R"({"initial_particles": {"random_beds": [{
      "count": 1200, "region": {"x_min_m": 0, "x_max_m": 0.03, "y_min_m": 0, "y_max_m": 0.0342}}]}})");
  ParticleStore store;
  place_initial_particles(c, store);
  EXPECT_EQ(store.size(), 1200U);
}

}  // namespace
}  // namespace riser
