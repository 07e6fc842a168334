#pragma once

// The momentum that particles and gas exchange through drag in one step (paper eqs 13-16 and
// 20-21), kept as a ledger from stage 1, where each particle takes its drag, to stage 4, where
// the gas receives the opposite force. A particle's drag over the step is linear in the gas
// velocity at it: dv_drag = gain u* + offset (DragUpdate), where u* = sum_f w_f u_f + u_sides is
// the solved faces' part and the sides' part (face_weights.hpp), the latter held fixed over the
// step; with coupling.undisturbed_gas_velocity the particle's own disturbance, added back, is
// held with it (self_disturbance.hpp). The gas receives the same linear law: the solved faces' part
// implicit (a diagonal coefficient gain w_f on each face), the rest explicit and spread by the
// spreading weights, which sum to one. So the two totals cancel for whatever velocity the gas solve
// ends with; after the solve each particle's drag is re-evaluated with the new gas velocity.

#include <cstdint>
#include <vector>

#include "sim/core/vec2.hpp"
#include "sim/gas/gas_solver.hpp"
#include "sim/models/coupling/face_weights.hpp"
#include "sim/particles/particle_store.hpp"

namespace riser {

// One entry per particle present at stage 1, in store order.
struct DragLedger {
  std::vector<std::uint64_t> id;
  std::vector<FaceWeights<UFaceIdx>> u_weights;
  std::vector<FaceWeights<VFaceIdx>> v_weights;
  std::vector<double> mass;
  std::vector<double> diameter;
  std::vector<double> gain;        // of the drag update, for both components
  std::vector<Vec2> offset;        // m/s: drag velocity change = gain * u* + offset
  std::vector<Vec2> gas_velocity;  // u* at the particle at stage 1
  // m/s: the part of u* fixed over the step: the sides' part, and with
  // coupling.undisturbed_gas_velocity the particle's own disturbance added back.
  std::vector<Vec2> side_velocity;
  std::vector<std::uint8_t> held;      // 1: asleep at stage 1, its supports took its drag
  std::vector<std::int64_t> survivor;  // store index after stage 2, -1 for particles that left
  // coupling.undisturbed_gas_velocity: the sum of |undisturbed - seen gas velocity| over the
  // particles (m/s) and how many of them the estimate's limit held (self_disturbance.hpp).
  double self_disturbance_sum_m_s = 0.0;
  std::int64_t self_disturbance_limited = 0;

  std::size_t size() const { return id.size(); }
  void clear();
  // Starts a step's ledger of `count` entries, keeping its storage; each is then set by
  // set_place.
  void start(std::size_t count);
  // Entry k's particle and its place on the faces, not held and not yet matched; its drag comes
  // later (set_drag).
  void set_place(std::size_t k, std::uint64_t particle_id, const FaceWeights<UFaceIdx>& u_w,
                 const FaceWeights<VFaceIdx>& v_w, double particle_mass, double particle_diameter);
  // Appends an entry (set_place on a new last one).
  void place(std::uint64_t particle_id, const FaceWeights<UFaceIdx>& u_w,
             const FaceWeights<VFaceIdx>& v_w, double particle_mass, double particle_diameter);
  void set_drag(std::size_t k, double drag_gain, Vec2 drag_offset, Vec2 gas_velocity_at_particle,
                Vec2 sides_part);
  // Marks entry k as a sleeper whose supports take its drag (collisions.sleep).
  void hold(std::size_t k) { held[k] = 1; }
  void note_self_disturbance(double speed_m_s, bool limited) {
    self_disturbance_sum_m_s += speed_m_s;
    self_disturbance_limited += limited ? 1 : 0;
  }

 private:
  void resize(std::size_t count);
};

struct ExchangeReport {
  Vec2 particle_impulse{};  // N s: drag impulse on all particles over the step
  Vec2 gas_impulse{};       // N s: force on the gas over the step (slab of local mean depth)
  // |particle + gas impulse| over the sum of the magnitudes of the particle impulses.
  double relative_imbalance = 0.0;
};

// The slab depth of each face (eq 21, m; 0 where no particle is), and the particles' summed
// weights its mean is taken with. Kept between steps, so that a step allocates nothing.
struct FaceDepths {
  UFaceField u;
  VFaceField v;
  UFaceField u_weight;
  VFaceField v_weight;
};

// The slab depths of this step, from the particles placed in the ledger at stage 1: on each face
// the mean diameter of the particles on it, weighted by their spreading weights (eq 21).
// Computed once per step: the pressure-gradient force of stage 1 and the sources of stage 3
// divide by the same depths.
void compute_slab_depths(const DragLedger& ledger, const StaggeredGrid& grid, FaceDepths& depths);

// Matches the ledger to the particles left after stage 2 (the sequence keeps their order).
void match_survivors(DragLedger& ledger, const ParticleStore& store);

// Whose drag counts in implicit_drag_coefficients: the particles left after stage 2 (the gas
// takes the drag of those that left explicitly), or all placed at stage 1, before any has left.
enum class CoupledParticles { survivors, all };

// The implicit drag coefficient on each face, per metre of depth (kg/(s m)): each particle's
// m gain / dt by its interpolation weights, over the face's slab depth (eq 21).
void implicit_drag_coefficients(const DragLedger& ledger, double dt, const FaceDepths& depths,
                                CoupledParticles particles, UFaceField& u, VFaceField& v);

// Momentum sources of the gas (N per metre of depth on each face's control volume) for stage 4:
// the force of eq 20 over the slab depth of eq 21 (compute_slab_depths). Particles that left
// during the step keep their stage-1 drag, explicitly.
void assemble_momentum_sources(const DragLedger& ledger, const StaggeredGrid& grid, double dt,
                               const FaceDepths& depths, MomentumSources& sources);

// After the gas solve: each surviving particle's drag with the new gas velocity, and the
// balance of the exchanged momentum.
ExchangeReport reconcile_drag(const DragLedger& ledger, ParticleStore& store, const GasState& gas,
                              const MomentumSources& sources, const FaceDepths& depths, double dt);

}  // namespace riser
