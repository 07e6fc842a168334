#include "sim/particles/particle_model.hpp"

#include <algorithm>

namespace riser {
namespace {

SideBehaviour behaviour(const Boundary& boundary, Side side) {
  switch (boundary.kind) {
    case BoundaryKind::periodic:
      return {SideAction::periodic, {}};
    case BoundaryKind::outlet:
      return {boundary.outlet_particles == ParticleExit::remove ? SideAction::remove
                                                                : SideAction::reflect,
              {}};
    case BoundaryKind::velocity_inlet:
      return {boundary.inlet_particles == ParticleExit::remove ? SideAction::remove
                                                               : SideAction::reflect,
              {}};
    case BoundaryKind::wall: {
      const double u = boundary.wall_tangential_velocity_m_s;
      const bool horizontal = side == Side::bottom || side == Side::top;
      return {SideAction::reflect, horizontal ? Vec2{u, 0.0} : Vec2{0.0, u}};
    }
  }
  return {};
}

}  // namespace

ParticleModel::ParticleModel(const Case& c)
    : width_m(c.domain.width_m),
      height_m(c.domain.height_m),
      contacts(c),
      remedy(c.collisions.collapse_remedy),
      sleep(c.collisions.sleep),
      up(c.gravity_m_s2 == Vec2{} ? Vec2{} : -c.gravity_m_s2 / norm(c.gravity_m_s2)),
      collisions(c.collisions.enabled),
      spins(contacts.any_friction()),
      max_collisions_per_particle(c.collisions.max_collisions_per_particle_per_step),
      species(c.species),
      gravity_m_s2(c.gravity_m_s2),
      cell_size_in_diameters(c.collisions.search_cell_diameters) {
  for (const Side side : kAllSides) {
    sides[static_cast<std::size_t>(side)] = behaviour(c.boundaries[side], side);
  }
}

double ParticleModel::largest_diameter() const {
  double largest = 0.0;
  for (const Species& s : species)
    largest = std::max(largest, s.diameter_m);
  return largest;
}

}  // namespace riser
