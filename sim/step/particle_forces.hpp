#pragma once

// Stage 1 of a time step: the velocity change of every particle over dt from the forces of
// paper eq 12, applied before the free flight of stage 2 (the paper's "free flight step" with
// straight-line motion between collisions; docs/design.md section 1.3). Without gas the only force
// is gravity, whose uniform acceleration the kick v += g dt integrates exactly; sleepers
// (collisions.sleep) rest on their supports, which hold their weight.

#include "sim/core/vec2.hpp"
#include "sim/particles/particle_store.hpp"

namespace riser {

void apply_gravity(ParticleStore& store, Vec2 gravity_m_s2, double dt);

}  // namespace riser
