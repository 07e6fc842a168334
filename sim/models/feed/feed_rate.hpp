#pragma once

// Particles per second of a solids feed given as a mass rate per metre of feed opening.
// Depth convention: the 2D domain is a slab one mean particle diameter deep (paper eq 21), and
// each simulated particle counts as a full sphere of mass rho pi d^3 / 6, so a monolayer feed of
// G kg/(s m) through an opening of length L inserts G L / m_mean particles per second, and the
// equivalent 3D solids flux is G / d_mean kg/(m^2 s).

#include <cmath>
#include <cstdint>
#include <numbers>

namespace riser {

// Mass of a solid sphere (kg) from its diameter (m) and density (kg/m^3).
constexpr double sphere_mass(double diameter_m, double density_kg_m3) {
  return density_kg_m3 * std::numbers::pi * diameter_m * diameter_m * diameter_m / 6.0;
}

// Particles per second (1/s) from a monolayer mass rate G (kg/(s m)), the opening length L (m)
// and the number-weighted mean particle mass (kg).
constexpr double feed_particles_per_s(double mass_rate_kg_s_per_m, double opening_m,
                                      double mean_particle_mass_kg) {
  return mass_rate_kg_s_per_m * opening_m / mean_particle_mass_kg;
}

// Mass per metre of slab depth (kg/m) that one particle stands for: its full sphere over its own
// diameter, the slab it represents being one diameter deep (paper eq 21); Gs counts it the same.
constexpr double sphere_mass_per_depth(double diameter_m, double density_kg_m3) {
  return sphere_mass(diameter_m, density_kg_m3) / diameter_m;
}

// Whole particles nearest to a solids inventory of M kg per metre of slab depth, from the
// number-weighted mean mass per depth of one particle (kg/m).
inline std::int64_t inventory_particle_count(double mass_kg_per_m,
                                             double mean_mass_per_depth_kg_m) {
  return std::llround(mass_kg_per_m / mean_mass_per_depth_kg_m);
}

}  // namespace riser
