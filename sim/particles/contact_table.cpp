#include "sim/particles/contact_table.hpp"

#include <algorithm>

namespace riser {
namespace {

ContactCoefficients coefficients(const ContactParameters& p) {
  return {p.restitution, p.friction, p.tangential_restitution};
}

ContactCoefficients overridden(const ContactOverride& o, const ContactParameters& base) {
  return {o.restitution.value_or(base.restitution), o.friction.value_or(base.friction),
          o.tangential_restitution.value_or(base.tangential_restitution)};
}

std::size_t species_index(const Case& c, const std::string& name) {
  const auto found = std::find_if(c.species.begin(), c.species.end(),
                                  [&name](const Species& s) { return s.name == name; });
  return static_cast<std::size_t>(found - c.species.begin());
}

}  // namespace

ContactTable::ContactTable(const Case& c)
    : species_(c.species.size()),
      pairs_(species_ * species_, coefficients(c.collisions.particle_particle)),
      walls_(species_, coefficients(c.collisions.particle_wall)) {
  for (const PairOverride& pair : c.collisions.pair_overrides) {
    const std::size_t a = species_index(c, pair.species[0]);
    const std::size_t b = species_index(c, pair.species[1]);
    const ContactCoefficients value = overridden(pair.contact, c.collisions.particle_particle);
    pairs_[a * species_ + b] = value;
    pairs_[b * species_ + a] = value;
  }
  for (const WallOverride& wall : c.collisions.wall_overrides) {
    walls_[species_index(c, wall.species)] = overridden(wall.contact, c.collisions.particle_wall);
  }
}

bool ContactTable::any_friction() const {
  const auto rough = [](const ContactCoefficients& k) { return k.friction > 0.0; };
  return std::any_of(pairs_.begin(), pairs_.end(), rough) ||
         std::any_of(walls_.begin(), walls_.end(), rough);
}

}  // namespace riser
