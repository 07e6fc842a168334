#pragma once

// How a count of particles is shared between species by number fractions: the random beds place
// these counts, and validation checks that they fit their regions.

#include <cstdint>
#include <vector>

#include "sim/case/case.hpp"

namespace riser {

// Splits `count` particles over species by number fraction (largest remainder), in species order.
std::vector<std::int64_t> split_by_fractions(std::int64_t count, const SpeciesFractions& fractions,
                                             const std::vector<Species>& species);

// Number-weighted mean over the fractions of one particle's mass per metre of slab depth (kg/m);
// species the fractions name that do not exist count as none.
double mean_mass_per_depth(const SpeciesFractions& fractions, const std::vector<Species>& species);

// The particles a random bed places: its count, or the whole number nearest to its mass per metre
// of slab depth over the number-weighted mean of m/d of its species; 0 when its fractions name no
// known species (validation reports that).
std::int64_t bed_particle_count(const RandomBed& bed, const std::vector<Species>& species);

}  // namespace riser
