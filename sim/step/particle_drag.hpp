#pragma once

// Stage 1 of a time step with gas: each particle's velocity change over dt from drag and
// gravity (paper eqs 12-16), integrated exactly for a relaxation time frozen over the step
// (exponential_drag_update), so that it stays stable when the relaxation time is far below dt.
// The gas velocity at the particle is interpolated from the faces and the sides (face_weights.hpp),
// the porosity taken in its cell; with coupling.pressure_gradient_force the pressure-gradient force
// of eq 12 joins gravity: on each face's control volume the particles take the share (1 - eps) of
// the gradient that the gas (eq 18, -eps grad p) leaves, which is -V_p grad p per particle when the
// 2D and 3D solids fractions agree (they do not under eq 23, hence the share). With
// coupling.undisturbed_gas_velocity the gas velocity is the one without the particle's own
// disturbance (self_disturbance.hpp). Each particle's drag goes into the ledger for the gas
// (momentum_exchange.hpp).

#include "sim/case/case.hpp"
#include "sim/gas/gas_solver.hpp"
#include "sim/models/coupling/drag_model.hpp"
#include "sim/models/coupling/face_weights.hpp"
#include "sim/particles/particle_store.hpp"
#include "sim/step/momentum_exchange.hpp"

namespace riser {

struct DragSettings {
  GasProperties gas{};
  double porosity_exponent = 4.7;  // of the drag: drag_porosity_exponent
  bool pressure_gradient_force = false;
  bool undisturbed_gas_velocity = false;  // the drag sees the gas without the particle's own wake
  Vec2 gravity_m_s2{};
};

DragSettings drag_settings(const Case& c);

// Work arrays of the stage, kept between steps so that a step allocates nothing: each
// particle's cell porosity, porosity function and drag update, gathered into contiguous arrays
// for the vectorised drag pass; with coupling.undisturbed_gas_velocity, the particles' implicit
// drag coefficient on each face.
struct DragWork {
  std::vector<double> porosity;
  std::vector<double> porosity_factor;            // eps^(1-n) of the particle's cell
  std::vector<double> step_over_relaxation_time;  // dt / tau
  std::vector<double> gain;
  std::vector<double> lag_s;
  UFaceField u_coupling;
  VFaceField v_coupling;
  // The pressure-gradient force (DragSettings::pressure_gradient_force): the particle volume
  // on each face, the gradient there, and the force per unit particle volume.
  UFaceField u_volume, u_gradient, u_buoyancy;
  VFaceField v_volume, v_gradient, v_buoyancy;
};

// Cell of the grid that holds a point (clamped into the grid).
CellIdx cell_of(const StaggeredGrid& grid, Vec2 position);

// The porosity factor eps^(1-n) of every cell (drag_porosity_factor), into `out` (resized to
// the grid).
void drag_porosity_factors(const CellField& porosity, double porosity_exponent, CellField& out);

// `porosity` is the cell porosity the drag sees (the gas's own, two-way), `porosity_factor`
// its eps^(1-n) by drag_porosity_factors. Fills the ledger (every particle's place and drag)
// and this step's slab depths (compute_slab_depths), for stage 3. The per-particle passes share
// `threads` threads, with the same result for any count.
void apply_drag_and_gravity(ParticleStore& store, const GasSolver& gas, const CellField& porosity,
                            const CellField& porosity_factor, const FaceInterpolation& faces,
                            const DragSettings& settings, double dt, int threads,
                            DragLedger& ledger, FaceDepths& depths, DragWork& work);

}  // namespace riser
