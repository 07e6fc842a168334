#include "sim/step/particle_forces.hpp"

namespace riser {

void apply_gravity(ParticleStore& store, Vec2 gravity_m_s2, double dt) {
  const Vec2 kick = dt * gravity_m_s2;
  for (Vec2& velocity : store.velocity)
    velocity += kick;
}

}  // namespace riser
