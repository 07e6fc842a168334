#include "sim/case/species_split.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "sim/models/feed/feed_rate.hpp"

namespace riser {

std::vector<std::int64_t> split_by_fractions(std::int64_t count, const SpeciesFractions& fractions,
                                             const std::vector<Species>& species) {
  std::vector<std::int64_t> counts(species.size(), 0);
  std::vector<std::pair<double, std::size_t>> remainders;
  std::int64_t assigned = 0;
  for (std::size_t s = 0; s < species.size(); ++s) {
    double fraction = 0.0;
    for (const auto& [name, value] : fractions) {
      if (name == species[s].name) fraction = value;
    }
    const double exact = fraction * static_cast<double>(count);
    counts[s] = static_cast<std::int64_t>(std::floor(exact));
    assigned += counts[s];
    remainders.emplace_back(exact - std::floor(exact), s);
  }
  std::stable_sort(remainders.begin(), remainders.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  for (std::size_t k = 0; assigned < count && k < remainders.size(); ++k, ++assigned) {
    ++counts[remainders[k].second];
  }
  return counts;
}

double mean_mass_per_depth(const SpeciesFractions& fractions, const std::vector<Species>& species) {
  double mean = 0.0;
  for (const auto& [name, fraction] : fractions) {
    for (const Species& s : species) {
      if (s.name == name) mean += fraction * sphere_mass_per_depth(s.diameter_m, s.density_kg_m3);
    }
  }
  return mean;
}

std::int64_t bed_particle_count(const RandomBed& bed, const std::vector<Species>& species) {
  if (bed.count) return *bed.count;
  const double mean = mean_mass_per_depth(bed.number_fractions, species);
  if (!bed.mass_kg_per_m || mean <= 0.0) return 0;
  return inventory_particle_count(*bed.mass_kg_per_m, mean);
}

}  // namespace riser
