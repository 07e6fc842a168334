#pragma once

// What the particle stages need to know of a case, resolved once: the domain and what each side
// does to particles, the contact coefficients, the collapse remedy, and which physics to skip.

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "sim/case/case.hpp"
#include "sim/core/box.hpp"
#include "sim/particles/contact_table.hpp"

namespace riser {

enum class SideAction : std::uint8_t { reflect, remove, periodic };

struct SideBehaviour {
  SideAction action = SideAction::reflect;
  Vec2 wall_velocity{};  // of the wall surface, for reflect
};

struct ParticleModel {
  explicit ParticleModel(const Case& c);

  double width_m;
  double height_m;
  std::array<SideBehaviour, 4> sides;  // indexed by Side
  ContactTable contacts;
  CollapseRemedy remedy;
  std::optional<Sleep> sleep;  // absent: no particle sleeps
  Vec2 up;                     // against gravity, a unit vector (0 without gravity)
  bool collisions;             // false: no collision search at all
  bool spins;                  // false: no friction anywhere, spins never change
  std::int64_t max_collisions_per_particle;
  std::vector<Species> species;
  Vec2 gravity_m_s2;
  // Cells of the collision search are this many largest diameters wide (at least 1).
  double cell_size_in_diameters;

  bool periodic_x() const { return sides[0].action == SideAction::periodic; }
  bool periodic_y() const { return sides[2].action == SideAction::periodic; }
  double largest_diameter() const;
  Box box() const { return {width_m, height_m, periodic_x(), periodic_y()}; }
};

}  // namespace riser
