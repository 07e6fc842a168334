#include "sim/gas/pressure_correction.hpp"

#include <cmath>

namespace riser {

double cell_mass_imbalance(const StaggeredGrid& g, const GasState& state, std::int32_t i,
                           std::int32_t j, double dt) {
  const auto eps = [&](std::int32_t a, std::int32_t b) {
    return state.eps[g.neighbour_cell(a, b)];
  };
  const double eps_p = eps(i, j);
  const double divergence = (0.5 * (eps_p + eps(i + 1, j)) * state.u[g.u_face_at(i + 1, j)] -
                             0.5 * (eps_p + eps(i - 1, j)) * state.u[g.u_face(i, j)]) *
                                g.dy() +
                            (0.5 * (eps_p + eps(i, j + 1)) * state.v[g.v_face_at(i, j + 1)] -
                             0.5 * (eps_p + eps(i, j - 1)) * state.v[g.v_face(i, j)]) *
                                g.dx();
  return (eps_p - state.eps_old[g.cell(i, j)]) * g.dx() * g.dy() / dt + divergence;
}

PressureCorrection::PressureCorrection(const StaggeredGrid& grid)
    : grid_(grid),
      system_{grid.nx(), grid.ny(), grid.periodic_x(), grid.periodic_y(),
              std::vector<Stencil5>(static_cast<std::size_t>(grid.cell_count()))},
      correction_(static_cast<std::size_t>(grid.cell_count()), 0.0) {}

PressureCorrectionReport PressureCorrection::correct(GasState& state, const UFaceField& d_u,
                                                     const VFaceField& d_v, double dt,
                                                     double pressure_relaxation,
                                                     bool new_coefficients) {
  const StaggeredGrid& g = grid_;
  const std::int32_t nx = g.nx();
  const std::int32_t ny = g.ny();
  const double dx = g.dx();
  const double dy = g.dy();
  const auto eps = [&](std::int32_t a, std::int32_t b) {
    return state.eps[g.neighbour_cell(a, b)];
  };
  PressureCorrectionReport report;
  for (std::int32_t j = 0; j < ny; ++j) {
    for (std::int32_t i = 0; i < nx; ++i) {
      const double eps_p = eps(i, j);
      Stencil5& row = system_.at(i, j);
      row.e = 0.5 * (eps_p + eps(i + 1, j)) * d_u[g.u_face_at(i + 1, j)] * dy;
      row.w = 0.5 * (eps_p + eps(i - 1, j)) * d_u[g.u_face(i, j)] * dy;
      row.n = 0.5 * (eps_p + eps(i, j + 1)) * d_v[g.v_face_at(i, j + 1)] * dx;
      row.s = 0.5 * (eps_p + eps(i, j - 1)) * d_v[g.v_face(i, j)] * dx;
      row.p = row.e + row.w + row.n + row.s;
      row.b = -cell_mass_imbalance(g, state, i, j, dt);
      if (!(std::fabs(row.b) <= report.largest_imbalance)) {
        report.largest_imbalance = std::fabs(row.b);
        report.largest_at = {i, j};
      }
      if (row.p == 0.0) row.p = 1.0;
    }
  }
  pin_to_zero(system_, 0, 0);
  if (new_coefficients) solver_.update(system_);
  const LinearSolveReport solved = solver_.solve(system_, correction_);
  report.solved = solved.converged;
  report.residual = solved.residual;
  if (!report.solved) return report;
  const auto pc = [&](std::int32_t i, std::int32_t j) {
    return correction_[static_cast<std::size_t>(j * nx + i)];
  };
  for (std::int32_t j = 0; j < ny; ++j) {
    for (std::int32_t i = 0; i < nx; ++i)
      state.p[g.cell(i, j)] += pressure_relaxation * pc(i, j);
  }
  for (std::int32_t j = 0; j < ny; ++j) {
    for (std::int32_t i = g.periodic_x() ? 0 : 1; i < nx; ++i) {
      const UFaceIdx face = g.u_face(i, j);
      state.u[face] += d_u[face] * (pc(g.column_at(i - 1), j) - pc(i, j));
    }
  }
  for (std::int32_t i = 0; i < nx; ++i) {
    for (std::int32_t j = g.periodic_y() ? 0 : 1; j < ny; ++j) {
      const VFaceIdx face = g.v_face(i, j);
      state.v[face] += d_v[face] * (pc(i, g.row_at(j - 1)) - pc(i, j));
    }
  }
  g.follow_periodic_duplicates(state.u);
  g.follow_periodic_duplicates(state.v);
  return report;
}

}  // namespace riser
