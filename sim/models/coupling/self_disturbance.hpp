#pragma once

// The undisturbed gas velocity at a particle (coupling.undisturbed_gas_velocity; docs/coupling.md,
// self-induced slip). Two-way, a particle's drag goes back onto the faces it reads its gas
// velocity from (eqs 20-21), so the gas it sees is slowed by its own drag, while the drag law
// (eqs 13-15) wants the gas velocity without the particle. As in Horwitz and Mani (2016) and
// Ireland and Desjardins (2017), the particle's own disturbance is estimated from the discrete
// momentum equation and added back. The disturbance leaves the particle in two ways, both in the
// frame of the grid, as the discrete equations see it: the gas carries it from face to face
// (upwind), and the particle moves on to faces its drag has not yet slowed. At the paper's cell
// Reynolds numbers (about 140) both outweigh the viscous decay those papers are built on.

#include <array>
#include <cmath>

#include "sim/core/vec2.hpp"
#include "sim/models/coupling/face_weights.hpp"

namespace riser {

// The steady conductances (kg/(s m), per metre of depth) of a face's control volume, dx by dy,
// that take a particle's disturbance away: the upwind outflow of gas at its velocity across x
// and y, into the next faces (Patankar 1980, ch. 5); the particle's own motion over the grid,
// which leaves the disturbance behind; and the four viscous conductances. `diagonal` is their sum.
struct DisturbanceConductance {
  double across_x = 0.0;
  double across_y = 0.0;
  double diagonal = 0.0;
};

inline DisturbanceConductance disturbance_conductance(Vec2 gas_velocity_m_s,
                                                      Vec2 particle_velocity_m_s, double porosity,
                                                      double density_kg_m3, double viscosity_pa_s,
                                                      double dx, double dy) {
  const double mass_flux = density_kg_m3 * porosity;
  const double across_x = mass_flux * std::fabs(gas_velocity_m_s.x) * dy;
  const double across_y = mass_flux * std::fabs(gas_velocity_m_s.y) * dx;
  const double moving_on = mass_flux * (std::fabs(particle_velocity_m_s.x) * dy +
                                        std::fabs(particle_velocity_m_s.y) * dx);
  const double viscous = 2.0 * viscosity_pa_s * porosity * (dy / dx + dx / dy);
  return {across_x, across_y, across_x + across_y + moving_on + viscous};
}

// The particle's own disturbance of one velocity component at the point, per newton of its
// drag ((m/s)/N): the force spread on the 2 x 2 block of faces (face k = 2 b + a, a along x, b
// along y) as a source spread[k] / depth[k] per metre of depth (eq 21), carried downstream in the
// block by the gas at `gas_velocity` (the upwind conductances), and read back with the
// interpolation weights. Faces beyond
// the block are taken undisturbed (upstream they are; downstream they do not feed back).
// `coupling[k]` is the other particles' implicit drag coefficient on face k (kg/(s m)): gas bound
// to them gives way less.
template <typename Face>
double self_disturbance_per_force(const FaceWeights<Face>& w, const std::array<double, 4>& depth,
                                  const std::array<double, 4>& coupling,
                                  const DisturbanceConductance& c, Vec2 gas_velocity_m_s) {
  const std::size_t a_up = gas_velocity_m_s.x >= 0.0 ? 0 : 1;
  const std::size_t b_up = gas_velocity_m_s.y >= 0.0 ? 0 : 1;
  std::array<double, 4> disturbance{};
  double read_back = 0.0;
  // Upstream corner first, then its two downstream neighbours, then the far corner.
  for (const auto [a, b] : {std::array<std::size_t, 2>{a_up, b_up},
                            {1 - a_up, b_up},
                            {a_up, 1 - b_up},
                            {1 - a_up, 1 - b_up}}) {
    const std::size_t k = 2 * b + a;
    double inflow = depth[k] > 0.0 ? w.spread[k] / depth[k] : 0.0;
    if (a != a_up) inflow += c.across_x * disturbance[2 * b + a_up];
    if (b != b_up) inflow += c.across_y * disturbance[2 * b_up + a];
    disturbance[k] = inflow / (c.diagonal + coupling[k]);
    read_back += w.weight[k] * disturbance[k];
  }
  return read_back;
}

// The undisturbed velocity u of one component from the one the particle sees: u = seen + G F(u),
// where G is self_disturbance_per_force and F(u) = beta u + force_offset the particle's drag (N)
// at gas velocity u. Closed form: u = (seen + G force_offset) / (1 - G beta). Where G beta
// exceeds 1/2 the particle's drag outweighs what carries its disturbance away (a nearly still
// gas, in whose slab the particle drags its own cell along) and the estimate no longer holds:
// the correction is then the one at G beta = 1/2, which doubles the slip seen, and `limited`
// says so.
struct UndisturbedVelocity {
  double value_m_s = 0.0;
  bool limited = false;
};

inline UndisturbedVelocity undisturbed_velocity(double seen_m_s, double per_force, double beta,
                                                double force_offset_n) {
  constexpr double kLargestShare = 0.5;
  const bool limited = per_force * beta > kLargestShare;
  const double g = limited ? kLargestShare / beta : per_force;
  return {(seen_m_s + g * force_offset_n) / (1.0 - g * beta), limited};
}

}  // namespace riser
