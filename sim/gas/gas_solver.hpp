#pragma once

// The gas phase: paper eqs 17-19 with the corrections of docs/coupling.md, on the staggered
// grid. Constant density; the porosity eps at cell centres weights every term; the viscous term
// is the diffusion div(eps mu grad u); time is implicit Euler or Crank-Nicolson (pressure always
// implicit); continuity includes d(eps)/dt. Momentum sources from particles come split into an
// explicit part and an implicit coefficient on the diagonal. GasSolver holds the fields and the
// two kinds of system and runs one pressure-velocity algorithm per step: SIMPLE and SIMPLEC in
// simple_algorithm.cpp, PISO in piso_algorithm.cpp. The momentum equations are in
// momentum_equation, the pressure correction in pressure_correction.

#include <array>
#include <cstdint>

#include "sim/case/case.hpp"
#include "sim/core/binary_archive.hpp"
#include "sim/gas/face_axis.hpp"
#include "sim/gas/gas_state.hpp"
#include "sim/gas/momentum_equation.hpp"
#include "sim/gas/pressure_correction.hpp"
#include "sim/gas/staggered_grid.hpp"

namespace riser {

struct GasStepReport {
  int outer_iterations = 0;  // of SIMPLE or SIMPLEC; 1 for PISO, which has none
  // Pressure corrections solved: one per outer iteration of SIMPLE or SIMPLEC, one per corrector
  // of PISO. What the step cost in pressure solves, whichever the algorithm.
  int pressure_corrections = 0;
  // Largest cell volume imbalance before the last correction, over U_ref dx (U_ref: the largest
  // boundary or initial speed, 1 m/s if all are zero).
  double mass_residual = 0.0;
  // Largest change of a face velocity in the last iteration, over U_ref.
  double velocity_change = 0.0;
  // Largest cell imbalance of continuity after the step, with its d(eps)/dt, over U_ref dx.
  double continuity_residual = 0.0;
  // PISO: what its correctors left unsolved of the momentum equations, the largest share a
  // further corrector would add to a face velocity (MomentumEquation::largest_neighbour_share),
  // over the largest gas speed on a face; 0 for SIMPLE and SIMPLEC, whose outer iterations
  // converge the momentum equations.
  double momentum_residual = 0.0;
};

class GasSolver {
 public:
  // The case must have a gas. The two momentum equations are assembled and solved at once when
  // threads > 1 (they are independent; the result is the same).
  explicit GasSolver(const Case& c, int threads = 1);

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

  // The inflow velocities and profiles of `next`'s inlets from the next step on; the kinds of
  // the sides stay as they are (case_steering.hpp).
  void steer(const Boundaries& next);

  // Net volume inflow through the sides, per metre of depth (m^2/s); negative for net outflow.
  double net_inflow() const;
  // Volume inflow through the velocity inlets alone, per metre of depth (m^2/s).
  double inlet_inflow() const;

  // Largest cell imbalance of continuity (eq 17 with d(eps)/dt over dt) with the present
  // velocities, over U_ref dx.
  double continuity_residual(double dt) const;

 private:
  template <typename Archive, typename Phase>
  static void transfer(Archive& archive, Phase& phase);
  void impose_boundary_velocities(double dt);
  void apply_boundary_velocities();
  void balance_outflow(double dt);
  MomentumSettings momentum_settings() const;
  // Assembles and solves both momentum equations (the predictor).
  void predict_velocities(double dt, bool update_d);
  PressureCorrectionReport correct_pressure(double dt, double relaxation, bool refactorize);
  // The pressure-velocity algorithms, each one gas step (simple_algorithm.cpp covers SIMPLEC).
  void run_simple(double dt, GasStepReport& report);
  void run_piso(double dt, GasStepReport& report);
  // MomentumEquation::largest_neighbour_share of both components after a corrector, over the
  // largest gas speed on a face (U_ref if the gas is at rest).
  double piso_momentum_residual();
  double largest_change(const UFaceField& u_before, const VFaceField& v_before) const;

  Case case_;
  Gas gas_;
  StaggeredGrid grid_;
  GasState state_;
  UFaceField u_old_;
  VFaceField v_old_;
  UFaceField u_previous_;  // the iterate before the present one
  VFaceField v_previous_;
  MomentumSources sources_;
  MomentumEquation<XFaces> u_equation_;
  MomentumEquation<YFaces> v_equation_;
  PressureCorrection pressure_;
  double u_ref_ = 1.0;
  int threads_ = 1;
  std::int64_t steps_ = 0;
  std::array<std::int32_t, 2> worst_cell_{};  // where continuity was worst, for messages
};

}  // namespace riser
