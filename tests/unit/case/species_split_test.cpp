// Sharing a count of particles between species (sim/case/species_split.cpp): the counts sum to
// the total, the largest remainders get the particles left over, a species without a fraction
// gets none.

#include "sim/case/species_split.hpp"

#include <gtest/gtest.h>

#include <numeric>

#include "sim/models/feed/feed_rate.hpp"

namespace riser {
namespace {

const std::vector<Species> kTwoSpecies = {{"sand", 7e-4, 2650.0}, {"alumina", 1.2e-3, 1350.0}};

TEST(SplitByFractions, SumsToTheCountAndGivesRemaindersToTheLargest) {
  const auto counts = split_by_fractions(748, {{"sand", 0.5}, {"alumina", 0.5}}, kTwoSpecies);
  EXPECT_EQ(counts, (std::vector<std::int64_t>{374, 374}));
  const auto thirds =
      split_by_fractions(10, {{"sand", 2.0 / 3.0}, {"alumina", 1.0 / 3.0}}, kTwoSpecies);
  EXPECT_EQ(thirds, (std::vector<std::int64_t>{7, 3}));  // 6.67 -> 7, 3.33 -> 3
  const auto odd = split_by_fractions(7, {{"sand", 0.5}, {"alumina", 0.5}}, kTwoSpecies);
  EXPECT_EQ(std::accumulate(odd.begin(), odd.end(), std::int64_t{0}), 7);
}

TEST(SplitByFractions, SpeciesWithoutFractionGetNone) {
  EXPECT_EQ(split_by_fractions(5, {{"alumina", 1.0}}, kTwoSpecies),
            (std::vector<std::int64_t>{0, 5}));
}

TEST(MeanMassPerDepth, IsTheNumberWeightedMeanOfEachSpeciesMOverD) {
  const double sand = sphere_mass(7e-4, 2650.0) / 7e-4;
  const double alumina = sphere_mass(1.2e-3, 1350.0) / 1.2e-3;
  EXPECT_DOUBLE_EQ(mean_mass_per_depth({{"sand", 0.25}, {"alumina", 0.75}}, kTwoSpecies),
                   0.25 * sand + 0.75 * alumina);
  EXPECT_EQ(mean_mass_per_depth({{"glass", 1.0}}, kTwoSpecies), 0.0);
}

TEST(BedParticleCount, IsTheCountOrTheMassOverTheMeanMassPerDepth) {
  RandomBed counted;
  counted.count = 748;
  EXPECT_EQ(bed_particle_count(counted, kTwoSpecies), 748);
  // The closed-loop reference inventory: 6283 sand particles are 4.272 kg per metre of depth.
  RandomBed weighed;
  weighed.number_fractions = {{"sand", 1.0}};
  weighed.mass_kg_per_m = 6283 * sphere_mass(7e-4, 2650.0) / 7e-4;
  EXPECT_NEAR(*weighed.mass_kg_per_m, 4.272, 1e-3);
  EXPECT_EQ(bed_particle_count(weighed, kTwoSpecies), 6283);
  weighed.number_fractions = {{"glass", 1.0}};
  EXPECT_EQ(bed_particle_count(weighed, kTwoSpecies), 0);
}

}  // namespace
}  // namespace riser
