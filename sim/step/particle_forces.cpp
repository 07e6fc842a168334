#include "sim/step/particle_forces.hpp"

namespace riser {

void apply_gravity(ParticleStore& store, Vec2 gravity_m_s2, double dt) {
  const Vec2 kick = dt * gravity_m_s2;
  for (std::size_t i = 0; i < store.size(); ++i) {
    if (store.asleep[i] == 0) store.velocity[i] += kick;
  }
}

}  // namespace riser
