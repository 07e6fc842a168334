#pragma once

// The gas phase: paper eqs 17-19 with the corrections of DESIGN.md section 2, solved by SIMPLE
// (Patankar 1980) on the staggered grid. Constant density; the porosity eps at cell centres
// weights every term; the viscous term is the diffusion div(eps mu grad u); convection is
// first-order upwind; time is implicit Euler or Crank-Nicolson (pressure always implicit);
// continuity includes d(eps)/dt. Momentum sources
// from particles come split into an explicit part and an implicit coefficient on the diagonal.

#include <array>
#include <cstdint>

#include "sim/case/case.hpp"
#include "sim/core/binary_archive.hpp"
#include "sim/gas/linear_solvers.hpp"
#include "sim/gas/staggered_grid.hpp"

namespace riser {

struct GasState {
  UFaceField u;       // m/s
  VFaceField v;       // m/s
  CellField p;        // Pa, relative to cell (0, 0)
  CellField eps;      // porosity at the end of the step
  CellField eps_old;  // porosity at its start
};

// Momentum sources on each face's control volume (N per metre of depth): the force on the gas
// is explicit - implicit * velocity, implicit >= 0.
struct MomentumSources {
  UFaceField u_explicit;
  UFaceField u_implicit;
  VFaceField v_explicit;
  VFaceField v_implicit;
};

struct GasStepReport {
  int simple_iterations = 0;
  // Largest cell volume imbalance before the last correction, over U_ref dx (U_ref: the largest
  // boundary or initial speed, 1 m/s if all are zero).
  double mass_residual = 0.0;
  // Largest change of a face velocity in the last iteration, over U_ref.
  double velocity_change = 0.0;
  // Largest cell imbalance of continuity after the step, with its d(eps)/dt, over U_ref dx.
  double continuity_residual = 0.0;
};

class GasPhase {
 public:
  // The case must have a gas.
  explicit GasPhase(const Case& c);

  const StaggeredGrid& grid() const { return grid_; }
  GasState& state() { return state_; }
  const GasState& state() const { return state_; }
  MomentumSources& sources() { return sources_; }
  const MomentumSources& sources() const { return sources_; }

  // One time step of dt; throws SimulationError when SIMPLE does not converge within the
  // case's iterations or a value is not finite.
  GasStepReport step(double dt);

  // The state between steps (fields and step count), for checkpoints.
  void save(BinaryWriter& out) const;
  void restore(BinaryReader& in);

  // Net volume inflow through the sides, per metre of depth (m^2/s); negative for net outflow.
  double net_inflow() const;

  // Largest cell imbalance of continuity (eq 17 with d(eps)/dt over dt) with the present
  // velocities, over U_ref dx.
  double continuity_residual(double dt) const;

 private:
  template <typename Archive, typename Phase>
  static void transfer(Archive& archive, Phase& phase);
  CellIdx neighbourhood_cell(std::int32_t i, std::int32_t j) const;
  double eps_at(std::int32_t i, std::int32_t j) const;
  double eps_old_at(std::int32_t i, std::int32_t j) const;
  void apply_boundary_velocities();
  void balance_outflow(double dt);
  void solve_u(double dt, UFaceField& d_u);
  void solve_v(double dt, VFaceField& d_v);
  // Solves the pressure correction with d_u, d_v (factorising its matrix again when
  // `refactorize`) and corrects p, u, v; returns the mass residual before the correction.
  double correct(double dt, const UFaceField& d_u, const VFaceField& d_v, bool refactorize);
  double imbalance(std::int32_t i, std::int32_t j, double dt) const;
  double theta() const;

  Case case_;
  Gas gas_;
  StaggeredGrid grid_;
  GasState state_;
  UFaceField u_old_;
  VFaceField v_old_;
  MomentumSources sources_;
  SymmetricStencil5Solver pressure_solver_;
  double u_ref_ = 1.0;
  std::int64_t steps_ = 0;
  std::array<std::int32_t, 2> worst_cell_{};  // where continuity was worst, for messages
};

}  // namespace riser
