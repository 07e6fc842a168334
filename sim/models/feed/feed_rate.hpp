#pragma once

// Particles per second of a solids feed given as a mass rate per metre of feed opening.
// Depth convention: the 2D domain is a slab one mean particle diameter deep (paper eq 21), and
// each simulated particle counts as a full sphere of mass rho pi d^3 / 6, so a monolayer feed of
// G kg/(s m) through an opening of length L inserts G L / m_mean particles per second, and the
// equivalent 3D solids flux is G / d_mean kg/(m^2 s).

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

}  // namespace riser
