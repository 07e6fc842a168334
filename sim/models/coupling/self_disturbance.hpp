#pragma once

// The undisturbed gas velocity at a particle (coupling.undisturbed_gas_velocity; docs/coupling.md,
// self-induced slip). Two-way, a particle's drag goes back onto the faces it reads its gas
// velocity from (eqs 20-21), so the gas it sees is slowed by its own drag, while the drag law
// (eqs 13-15) wants the gas velocity without the particle. As in Horwitz and Mani (2016) and
// Ireland and Desjardins (2017), the particle's own disturbance is estimated from the discrete
// momentum equation (linearised about the undisturbed gas) and added back. The disturbance leaves
// the particle in two ways, in the frame of the grid as the discrete equations see it: the gas
// carries it from face to face (upwind), and the particle moves on to faces its drag has not yet
// slowed. At the paper's cell Reynolds numbers (about 140) both outweigh the viscous decay those
// papers are built on.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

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

// Along one axis, the gas speed that carries the disturbance to the next face and the speed at
// which the particle leaves it behind. Moving against the gas, or across still gas, the particle
// leaves its disturbance at its own speed while the gas carries it on; moving with the gas, it
// follows what the gas carries, so only the difference of the two counts, for whichever is faster.
struct DisturbanceSpeeds {
  double carried = 0.0;
  double left_behind = 0.0;
};

inline DisturbanceSpeeds disturbance_speeds(double gas_m_s, double particle_m_s) {
  if (gas_m_s * particle_m_s <= 0.0) return {std::fabs(gas_m_s), std::fabs(particle_m_s)};
  const double excess = std::fabs(gas_m_s) - std::fabs(particle_m_s);
  return excess >= 0.0 ? DisturbanceSpeeds{excess, 0.0} : DisturbanceSpeeds{0.0, -excess};
}

inline DisturbanceConductance disturbance_conductance(Vec2 gas_velocity_m_s,
                                                      Vec2 particle_velocity_m_s, double porosity,
                                                      double density_kg_m3, double viscosity_pa_s,
                                                      double dx, double dy) {
  const double gas_density = density_kg_m3 * porosity;  // gas mass per volume of the mixture
  const DisturbanceSpeeds x = disturbance_speeds(gas_velocity_m_s.x, particle_velocity_m_s.x);
  const DisturbanceSpeeds y = disturbance_speeds(gas_velocity_m_s.y, particle_velocity_m_s.y);
  const double across_x = gas_density * x.carried * dy;
  const double across_y = gas_density * y.carried * dx;
  const double left_behind = gas_density * (x.left_behind * dy + y.left_behind * dx);
  const double viscous = 2.0 * viscosity_pa_s * porosity * (dy / dx + dx / dy);
  return {across_x, across_y, across_x + across_y + left_behind + viscous};
}

// The other particles' implicit drag coefficient on a face (kg/(s m)), per metre of depth, from
// the coefficient of all particles there (the gas's diagonal term of stage 3, sum of
// w beta / D_f) without the particle's own share w beta / D_f.
inline double other_particles_coupling(double all_particles, double own_weight, double beta,
                                       double depth_m) {
  if (depth_m <= 0.0) return 0.0;
  return std::max(all_particles - own_weight * beta / depth_m, 0.0);
}

// The particle's own disturbance of one velocity component at the point, per newton of its
// drag ((m/s)/N): the force spread on the 2 x 2 block of faces (face k = 2 b + a, a along x, b
// along y) as a source spread[k] / depth[k] per metre of depth (eq 21), carried downstream in the
// block by the gas at `gas_velocity` (the upwind conductances), and read back with the
// interpolation weights. Faces beyond the block are taken undisturbed: upstream they are, and
// downstream they feed nothing back to faces the particle reads. `coupling[k]` is the other
// particles' implicit drag coefficient on face k (other_particles_coupling): gas bound to them
// gives way less.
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
// the correction is then the one at G beta = 1/2, which doubles the slip seen (the most a
// correction of the particle's own wake should do: beyond it the wake would outrun the stream
// that made it), and `limited` says so.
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
