#include "sim/step/particle_forces.hpp"

#include "sim/step/resting_contacts.hpp"

namespace riser {

void apply_gravity(ParticleStore& store, Vec2 gravity_m_s2, double dt) {
  const Vec2 kick = dt * gravity_m_s2;
  const double g = norm(gravity_m_s2);
  const Vec2 up = g > 0.0 ? -gravity_m_s2 / g : Vec2{};
  for (std::size_t i = 0; i < store.size(); ++i) {
    if (!RestingContacts::holds(store, i, kick, up)) store.velocity[i] += kick;
  }
}

}  // namespace riser
