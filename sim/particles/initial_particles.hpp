#pragma once

// The particles of t = 0: the explicit list, then each random bed placed by random sequential
// addition without overlap (paper section 4: "setting randomly some particles at the bottom of
// the riser, and causing a small disturbance").

#include "sim/case/case.hpp"
#include "sim/particles/particle_store.hpp"

namespace riser {

// Attempts at a free position for one particle of a bed before the bed is reported as too
// crowded.
inline constexpr int kPlacementAttempts = 10000;

// Throws SimulationError naming the bed when a particle finds no free place.
void place_initial_particles(const Case& c, ParticleStore& store);

}  // namespace riser
