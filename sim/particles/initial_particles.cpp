#include "sim/particles/initial_particles.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "sim/case/species_split.hpp"
#include "sim/core/rng.hpp"
#include "sim/core/simulation_error.hpp"
#include "sim/particles/neighbour_grid.hpp"

namespace riser {
namespace {

std::uint8_t species_index(const Case& c, const std::string& name) {
  const auto found = std::find_if(c.species.begin(), c.species.end(),
                                  [&name](const Species& s) { return s.name == name; });
  return static_cast<std::uint8_t>(found - c.species.begin());
}

// Free-place queries over the particles placed so far.
class Placement {
 public:
  Placement(const Case& c, double largest_diameter)
      : box_{c.domain.width_m, c.domain.height_m, c.boundaries.left.kind == BoundaryKind::periodic,
             c.boundaries.bottom.kind == BoundaryKind::periodic},
        grid_(box_, largest_diameter) {
    grid_.clear(0);
  }

  bool is_free(const ParticleStore& store, Vec2 position, double radius) const {
    std::array<std::uint32_t, 9> cells{};
    const std::size_t count = grid_.neighbour_cells(grid_.cell_at(position), cells);
    for (std::size_t c = 0; c < count; ++c) {
      for (std::uint32_t j = grid_.first(cells[c]); j != NeighbourGrid::kNone; j = grid_.next(j)) {
        const Vec2 r = box_.minimum_image(position - store.position[j]);
        const double contact = radius + store.radius[j];
        if (norm_squared(r) < contact * contact) return false;
      }
    }
    return true;
  }

  void add(ParticleStore& store, const NewParticle& particle) {
    const std::size_t i = store.add(particle);
    grid_.insert(i, grid_.cell_at(particle.position));
  }

 private:
  Box box_;
  NeighbourGrid grid_;
};

void place_bed(const Case& c, std::size_t index, Placement& placement, ParticleStore& store) {
  const RandomBed& bed = c.initial_particles.random_beds[index];
  Rng rng(static_cast<std::uint64_t>(bed.seed.value_or(c.seed)),
          static_cast<std::uint64_t>(RngStream::random_bed) * 1000 + index);
  const std::int64_t count = bed_particle_count(bed, c.species);
  const std::vector<std::int64_t> counts =
      split_by_fractions(count, bed.number_fractions, c.species);
  // Larger particles first: random sequential addition packs mixtures better that way.
  std::vector<std::size_t> order(c.species.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&c](std::size_t a, std::size_t b) {
    return c.species[a].diameter_m > c.species[b].diameter_m;
  });
  std::int64_t placed = 0;
  for (const std::size_t s : order) {
    const double radius = 0.5 * c.species[s].diameter_m;
    for (std::int64_t k = 0; k < counts[s]; ++k) {
      NewParticle particle{.radius = radius,
                           .density = c.species[s].density_kg_m3,
                           .species = static_cast<std::uint8_t>(s),
                           .origin = ParticleOrigin::initial};
      bool free = false;
      for (int attempt = 0; attempt < kPlacementAttempts && !free; ++attempt) {
        particle.position = {rng.uniform(bed.region.x_min_m + radius, bed.region.x_max_m - radius),
                             rng.uniform(bed.region.y_min_m + radius, bed.region.y_max_m - radius)};
        free = placement.is_free(store, particle.position, radius);
      }
      if (!free) {
        std::ostringstream message;
        message << "random bed " << index << " (/initial_particles/random_beds/" << index
                << "): no free place for particle " << placed + 1 << " of " << count << " after "
                << kPlacementAttempts << " attempts; enlarge the region or lower the count";
        throw SimulationError(message.str());
      }
      const double a = bed.velocity_disturbance_m_s;
      particle.velocity = bed.velocity_m_s + Vec2{rng.uniform(-a, a), rng.uniform(-a, a)};
      placement.add(store, particle);
      ++placed;
    }
  }
}

}  // namespace

void place_initial_particles(const Case& c, ParticleStore& store) {
  double largest = 0.0;
  for (const Species& s : c.species)
    largest = std::max(largest, s.diameter_m);
  if (largest == 0.0) return;
  Placement placement(c, largest);
  for (const ExplicitParticle& p : c.initial_particles.particles) {
    const std::uint8_t s = species_index(c, p.species);
    placement.add(store, NewParticle{.position = p.position_m,
                                     .velocity = p.velocity_m_s,
                                     .spin = p.spin_rad_s,
                                     .radius = 0.5 * c.species[s].diameter_m,
                                     .density = c.species[s].density_kg_m3,
                                     .species = s,
                                     .origin = ParticleOrigin::initial});
  }
  for (std::size_t b = 0; b < c.initial_particles.random_beds.size(); ++b) {
    place_bed(c, b, placement, store);
  }
}

}  // namespace riser
