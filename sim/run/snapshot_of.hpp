#pragma once

// The state of a simulation as the output library's plain snapshot: gas fields at cell centres
// (the case's output.gas_fields) and the particles (when output.particles).

#include "sim/output/snapshot.hpp"
#include "sim/simulation.hpp"

namespace riser {

output::Snapshot snapshot_of(const Simulation& sim);

}  // namespace riser
