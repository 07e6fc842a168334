#pragma once

// The pressure correction of SIMPLE, SIMPLEC and PISO (Patankar 1980, section 6.7, on the
// porosity-weighted continuity equation 17 with d(eps)/dt): from the velocity-correction
// coefficients d of the momentum equations, the symmetric five-point equation for p' whose
// source is each cell's mass imbalance, solved to round-off (SymmetricStencil5Solver); then p +=
// alpha_p p' and each solved face velocity += d (p'_minus - p'_plus). Faces of prescribed velocity
// have d = 0, so the problem has Neumann sides and is fixed at cell (0, 0).

#include <array>
#include <cstdint>
#include <vector>

#include "sim/gas/gas_state.hpp"
#include "sim/gas/linear_solvers.hpp"

namespace riser {

// The continuity imbalance of cell (i, j), m^2/s per metre of depth: eps's change over dt
// times the cell area plus the net outflow of eps u through its faces (eq 17).
double cell_mass_imbalance(const StaggeredGrid& grid, const GasState& state, std::int32_t i,
                           std::int32_t j, double dt);

struct PressureCorrectionReport {
  double largest_imbalance = 0.0;  // before the correction, m^2/s per metre
  std::array<std::int32_t, 2> largest_at{};
  bool solved = false;
  double residual = 0.0;  // of the linear solve
};

class PressureCorrection {
 public:
  explicit PressureCorrection(const StaggeredGrid& grid);

  // Corrects state.p, state.u, state.v. `new_coefficients`: d has changed since the last
  // correction (the matrix is made again; the solver decides whether to factorise it, see
  // SymmetricStencil5Solver); else the last matrix (with the d it was made from) is used.
  PressureCorrectionReport correct(GasState& state, const UFaceField& d_u, const VFaceField& d_v,
                                   double dt, double pressure_relaxation, bool new_coefficients);

  // The pressure solver's factor, for checkpoints (SymmetricStencil5Solver::save).
  void save(BinaryWriter& out) const { solver_.save(out); }
  void restore(BinaryReader& in) { solver_.restore(in); }

 private:
  StaggeredGrid grid_;
  Stencil5System system_;
  std::vector<double> correction_;
  SymmetricStencil5Solver solver_;
};

}  // namespace riser
