#pragma once

// Internal to riser_output: the names inside a snapshot file, shared by the writer, the reader
// and the XDMF index files that point into it (docs/output.md).

#include <string>
#include <string_view>

namespace riser::output::layout {

constexpr char kGrid[] = "/grid";
constexpr char kXEdges[] = "/grid/x_edges";
constexpr char kYEdges[] = "/grid/y_edges";
constexpr char kGas[] = "/gas";
constexpr char kParticles[] = "/particles";
constexpr char kParticleId[] = "/particles/id";
constexpr char kParticlePosition[] = "/particles/position";
constexpr char kParticleVelocity[] = "/particles/velocity";
constexpr char kParticleSpin[] = "/particles/spin";
constexpr char kParticleDiameter[] = "/particles/diameter";
constexpr char kParticleSpecies[] = "/particles/species";
constexpr char kParticleOrigin[] = "/particles/origin";
constexpr char kSpeciesNames[] = "/species_names";

inline std::string gas_field(std::string_view name) {
  std::string path = kGas;
  path += '/';
  path += name;
  return path;
}

}  // namespace riser::output::layout
