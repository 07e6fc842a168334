#include "sim/gas/gas_solver.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <string>

#include "sim/core/simulation_error.hpp"
#include "sim/models/boundary/inflow_profile.hpp"

namespace riser {
namespace {

using Index = std::int32_t;

// Momentum systems are strongly diagonally dominant (the transient term alone is rho dx dy / dt
// against convective coefficients rho u dx), so line TDMA reaches a residual of 1e-10 in a few
// sweeps, three times faster than the sparse LU on the paper's grid (measured: 64 -> 20 ms per
// coupled step at 22 x 44). The pressure correction, a symmetric Poisson problem, is solved
// directly by SymmetricStencil5Solver.
void solve_momentum(const Stencil5System& system, std::vector<double>& x) {
  constexpr double kTolerance = 1e-10;
  constexpr int kMaxSweeps = 200;
  const LinearSolveReport report =
      solve_stencil5(system, x, LinearSolver::line_tdma, kTolerance, kMaxSweeps);
  if (!report.converged) {
    throw SimulationError("gas solver: a momentum system did not converge in " +
                          std::to_string(kMaxSweeps) + " line-TDMA sweeps (residual " +
                          std::to_string(report.residual) + "); lower time.dt_s");
  }
}

bool periodic(const Boundary& b) {
  return b.kind == BoundaryKind::periodic;
}

// Tangential gas velocity a side imposes (walls their surface speed, inlets none), or nothing
// for an outlet, where the tangential velocity has zero normal gradient.
std::optional<double> tangential_velocity(const Boundary& b) {
  switch (b.kind) {
    case BoundaryKind::wall:
      return b.wall_tangential_velocity_m_s;
    case BoundaryKind::velocity_inlet:
      return 0.0;
    case BoundaryKind::outlet:
    case BoundaryKind::periodic:
      return std::nullopt;
  }
  return std::nullopt;
}

Index wrap(Index k, Index n) {
  return (k % n + n) % n;
}

// Upwind-plus-diffusion coefficients of one control-volume face (Patankar 1980, ch. 5): the
// neighbour on the + side gets D + max(-F, 0), the one on the - side D + max(F, 0).
double upwind_plus(double diffusion, double flux) {
  return diffusion + std::max(-flux, 0.0);
}
double upwind_minus(double diffusion, double flux) {
  return diffusion + std::max(flux, 0.0);
}

}  // namespace

GasPhase::GasPhase(const Case& c)
    : case_(c),
      gas_(c.gas.value()),
      grid_(static_cast<Index>(gas_.grid.nx), static_cast<Index>(gas_.grid.ny), c.domain.width_m,
            c.domain.height_m) {
  state_.u = grid_.u_field(gas_.initial_velocity_m_s.x);
  state_.v = grid_.v_field(gas_.initial_velocity_m_s.y);
  state_.p = grid_.cell_field(0.0);
  state_.eps = grid_.cell_field(1.0);
  state_.eps_old = grid_.cell_field(1.0);
  sources_ = {grid_.u_field(), grid_.u_field(), grid_.v_field(), grid_.v_field()};
  double speed = norm(gas_.initial_velocity_m_s);
  for (const Side side : kAllSides) {
    const Boundary& b = c.boundaries[side];
    speed = std::max(speed, std::fabs(b.wall_tangential_velocity_m_s));
    if (b.kind == BoundaryKind::velocity_inlet) {
      const bool horizontal = side == Side::bottom || side == Side::top;
      const double length = horizontal ? c.domain.width_m : c.domain.height_m;
      speed = std::max(speed, std::fabs(inflow_volume_rate(b, length) / length));
    }
  }
  u_ref_ = speed > 0.0 ? speed : 1.0;
  apply_boundary_velocities();
  balance_outflow(c.time.dt_s);
}

double GasPhase::theta() const {
  return gas_.solver.time_scheme == TimeScheme::crank_nicolson ? 0.5 : 1.0;
}

CellIdx GasPhase::neighbourhood_cell(Index i, Index j) const {
  // Outside the grid: the partner cell across a periodic side, else the nearest cell (zero
  // normal gradient of porosity at the other sides).
  const Index nx = grid_.nx();
  const Index ny = grid_.ny();
  if (i < 0 || i >= nx)
    i = periodic(case_.boundaries.left) ? wrap(i, nx) : std::clamp(i, 0, nx - 1);
  if (j < 0 || j >= ny)
    j = periodic(case_.boundaries.bottom) ? wrap(j, ny) : std::clamp(j, 0, ny - 1);
  return grid_.cell(i, j);
}

double GasPhase::eps_at(Index i, Index j) const {
  return state_.eps[neighbourhood_cell(i, j)];
}

double GasPhase::eps_old_at(Index i, Index j) const {
  return state_.eps_old[neighbourhood_cell(i, j)];
}

double GasPhase::net_inflow() const {
  double inflow = 0.0;
  const Index nx = grid_.nx();
  const Index ny = grid_.ny();
  if (!periodic(case_.boundaries.left)) {
    for (Index j = 0; j < ny; ++j) {
      inflow += eps_at(0, j) * state_.u[grid_.u_face(0, j)] * grid_.dy();
      inflow -= eps_at(nx - 1, j) * state_.u[grid_.u_face(nx, j)] * grid_.dy();
    }
  }
  if (!periodic(case_.boundaries.bottom)) {
    for (Index i = 0; i < nx; ++i) {
      inflow += eps_at(i, 0) * state_.v[grid_.v_face(i, 0)] * grid_.dx();
      inflow -= eps_at(i, ny - 1) * state_.v[grid_.v_face(i, ny)] * grid_.dx();
    }
  }
  return inflow;
}

void GasPhase::apply_boundary_velocities() {
  const Index nx = grid_.nx();
  const Index ny = grid_.ny();
  const Boundaries& b = case_.boundaries;
  // Normal velocity on a side: walls 0, inlets their superficial inflow over eps, outlets zero
  // gradient (balanced afterwards), periodic sides equal to their partner.
  const auto normal = [](const Boundary& side, double& face, double inner, double along, double eps,
                         double inward) {
    switch (side.kind) {
      case BoundaryKind::wall:
        face = 0.0;
        break;
      case BoundaryKind::velocity_inlet:
        face = inward * inflow_velocity_at(side, along) / eps;
        break;
      case BoundaryKind::outlet:
        face = inner;
        break;
      case BoundaryKind::periodic:
        break;
    }
  };
  for (Index j = 0; j < ny; ++j) {
    UFaceField& u = state_.u;
    if (periodic(b.left)) {
      u[grid_.u_face(nx, j)] = u[grid_.u_face(0, j)];
      continue;
    }
    const double y = (j + 0.5) * grid_.dy();
    normal(b.left, u[grid_.u_face(0, j)], u[grid_.u_face(1, j)], y, eps_at(0, j), 1.0);
    normal(b.right, u[grid_.u_face(nx, j)], u[grid_.u_face(nx - 1, j)], y, eps_at(nx - 1, j), -1.0);
  }
  for (Index i = 0; i < nx; ++i) {
    VFaceField& v = state_.v;
    if (periodic(b.bottom)) {
      v[grid_.v_face(i, ny)] = v[grid_.v_face(i, 0)];
      continue;
    }
    const double x = (i + 0.5) * grid_.dx();
    normal(b.bottom, v[grid_.v_face(i, 0)], v[grid_.v_face(i, 1)], x, eps_at(i, 0), 1.0);
    normal(b.top, v[grid_.v_face(i, ny)], v[grid_.v_face(i, ny - 1)], x, eps_at(i, ny - 1), -1.0);
  }
}

void GasPhase::balance_outflow(double dt) {
  // What flows in, less what the changing porosity stores, leaves through the outlets.
  double stored = 0.0;
  for (std::size_t k = 0; k < state_.eps.size(); ++k) {
    stored += state_.eps.values()[k] - state_.eps_old.values()[k];
  }
  stored *= grid_.dx() * grid_.dy() / dt;
  const Index nx = grid_.nx();
  const Index ny = grid_.ny();
  const Boundaries& b = case_.boundaries;
  double inflow = 0.0;
  double outflow = 0.0;
  double outlet_span = 0.0;  // sum of eps times face length over outlet faces
  const auto visit = [&](const Boundary& side, double face, double eps_length, double inward) {
    if (side.kind == BoundaryKind::outlet) {
      outflow -= inward * face * eps_length;
      outlet_span += eps_length;
    } else {
      inflow += inward * face * eps_length;
    }
  };
  if (!periodic(b.left)) {
    for (Index j = 0; j < ny; ++j) {
      visit(b.left, state_.u[grid_.u_face(0, j)], eps_at(0, j) * grid_.dy(), 1.0);
      visit(b.right, state_.u[grid_.u_face(nx, j)], eps_at(nx - 1, j) * grid_.dy(), -1.0);
    }
  }
  if (!periodic(b.bottom)) {
    for (Index i = 0; i < nx; ++i) {
      visit(b.bottom, state_.v[grid_.v_face(i, 0)], eps_at(i, 0) * grid_.dx(), 1.0);
      visit(b.top, state_.v[grid_.v_face(i, ny)], eps_at(i, ny - 1) * grid_.dx(), -1.0);
    }
  }
  if (outlet_span == 0.0) return;
  const double required = inflow - stored;
  // Scale the extrapolated outflow to the required one; spread it evenly if there is none.
  const bool scale = outflow > 1e-9 * u_ref_ * outlet_span;
  const double factor = scale ? required / outflow : 0.0;
  const double uniform = required / outlet_span;
  const auto fix = [&](const Boundary& side, double& face, double inward) {
    if (side.kind == BoundaryKind::outlet) face = scale ? face * factor : -inward * uniform;
  };
  if (!periodic(b.left)) {
    for (Index j = 0; j < ny; ++j) {
      fix(b.left, state_.u[grid_.u_face(0, j)], 1.0);
      fix(b.right, state_.u[grid_.u_face(nx, j)], -1.0);
    }
  }
  if (!periodic(b.bottom)) {
    for (Index i = 0; i < nx; ++i) {
      fix(b.bottom, state_.v[grid_.v_face(i, 0)], 1.0);
      fix(b.top, state_.v[grid_.v_face(i, ny)], -1.0);
    }
  }
}

void GasPhase::solve_u(double dt, UFaceField& d_u) {
  const Index nx = grid_.nx();
  const Index ny = grid_.ny();
  const double dx = grid_.dx();
  const double dy = grid_.dy();
  const double rho = gas_.density_kg_m3;
  const double mu = gas_.viscosity_pa_s;
  const double th = theta();
  const double alpha = gas_.solver.velocity_relaxation;
  const Boundaries& b = case_.boundaries;
  const bool px = periodic(b.left);
  const bool py = periodic(b.bottom);
  const Index columns = px ? nx : nx + 1;
  const UFaceField& u = state_.u;
  const VFaceField& v = state_.v;
  const auto uf = [&](Index i, Index j) { return grid_.u_face(px ? wrap(i, nx) : i, j); };
  Stencil5System system{columns, ny, px, py,
                        std::vector<Stencil5>(static_cast<std::size_t>(columns * ny))};
  d_u = grid_.u_field(0.0);
  for (Index j = 0; j < ny; ++j) {
    for (Index i = 0; i < columns; ++i) {
      Stencil5& row = system.at(i, j);
      const UFaceIdx face = grid_.u_face(i, j);
      if (!px && (i == 0 || i == nx)) {
        row = Stencil5{1.0, 0.0, 0.0, 0.0, 0.0, u[face]};
        continue;
      }
      const Index iw = px ? wrap(i - 1, nx) : i - 1;
      const Index ie = i;
      const double eps_w = eps_at(iw, j);
      const double eps_e = eps_at(ie, j);
      const double eps_f = 0.5 * (eps_w + eps_e);
      const double eps_f_old = 0.5 * (eps_old_at(iw, j) + eps_old_at(ie, j));
      const double eps_n = 0.25 * (eps_w + eps_e + eps_at(iw, j + 1) + eps_at(ie, j + 1));
      const double eps_s = 0.25 * (eps_w + eps_e + eps_at(iw, j - 1) + eps_at(ie, j - 1));
      const double f_e = rho * eps_e * 0.5 * (u[face] + u[uf(i + 1, j)]) * dy;
      const double f_w = rho * eps_w * 0.5 * (u[uf(i - 1, j)] + u[face]) * dy;
      const double f_n =
          rho * eps_n * 0.5 * (v[grid_.v_face(iw, j + 1)] + v[grid_.v_face(ie, j + 1)]) * dx;
      const double f_s = rho * eps_s * 0.5 * (v[grid_.v_face(iw, j)] + v[grid_.v_face(ie, j)]) * dx;
      const double a_e = upwind_plus(eps_e * mu * dy / dx, f_e);
      const double a_w = upwind_minus(eps_w * mu * dy / dx, f_w);
      double a_n = upwind_plus(eps_n * mu * dx / dy, f_n);
      double a_s = upwind_minus(eps_s * mu * dx / dy, f_s);
      double neighbours_old = a_e * u_old_[uf(i + 1, j)] + a_w * u_old_[uf(i - 1, j)];
      double sum = a_e + a_w;
      double boundary = 0.0;  // Dirichlet neighbours: coefficient times value, implicit
      // North and south: an interior row, a periodic wrap, or a side.
      const auto vertical = [&](bool at_edge, const Boundary& side, double& a, double flux,
                                double plus_sign, Index j_neighbour) {
        if (!at_edge || py) {
          const UFaceIdx other = grid_.u_face(i, py ? wrap(j_neighbour, ny) : j_neighbour);
          neighbours_old += a * u_old_[other];
          sum += a;
          return;
        }
        const std::optional<double> tangential = tangential_velocity(side);
        if (tangential) {
          const double wall = eps_f * mu * dx / (0.5 * dy) + std::max(-plus_sign * flux, 0.0);
          sum += wall;
          boundary += wall * *tangential;
          neighbours_old += wall * *tangential;
        }
        a = 0.0;
      };
      vertical(j + 1 == ny, b.top, a_n, f_n, 1.0, j + 1);
      vertical(j == 0, b.bottom, a_s, f_s, -1.0, j - 1);
      row.e = th * a_e;
      row.w = th * a_w;
      row.n = th * a_n;
      row.s = th * a_s;
      const double volume = dx * dy;
      const double transient = rho * eps_f * volume / dt;
      const double imbalance = f_e - f_w + f_n - f_s;
      double a_p = th * sum + transient + std::max(imbalance, 0.0) + sources_.u_implicit[face];
      double rhs = rho * eps_f_old * volume / dt * u_old_[face] +
                   std::max(-imbalance, 0.0) * u[face] + th * boundary +
                   (1.0 - th) * (neighbours_old - sum * u_old_[face]) -
                   eps_f * (state_.p[grid_.cell(ie, j)] - state_.p[grid_.cell(iw, j)]) * dy +
                   eps_f * rho * case_.gravity_m_s2.x * volume + sources_.u_explicit[face];
      a_p /= alpha;
      rhs += (1.0 - alpha) * a_p * u[face];
      row.p = a_p;
      row.b = rhs;
      d_u[face] = eps_f * dy / a_p;
    }
  }
  std::vector<double> x(system.rows.size());
  for (Index j = 0; j < ny; ++j) {
    for (Index i = 0; i < columns; ++i)
      x[static_cast<std::size_t>(j * columns + i)] = u[grid_.u_face(i, j)];
  }
  solve_momentum(system, x);
  for (Index j = 0; j < ny; ++j) {
    for (Index i = 0; i < columns; ++i)
      state_.u[grid_.u_face(i, j)] = x[static_cast<std::size_t>(j * columns + i)];
    if (px) state_.u[grid_.u_face(nx, j)] = state_.u[grid_.u_face(0, j)];
  }
}

void GasPhase::solve_v(double dt, VFaceField& d_v) {
  const Index nx = grid_.nx();
  const Index ny = grid_.ny();
  const double dx = grid_.dx();
  const double dy = grid_.dy();
  const double rho = gas_.density_kg_m3;
  const double mu = gas_.viscosity_pa_s;
  const double th = theta();
  const double alpha = gas_.solver.velocity_relaxation;
  const Boundaries& b = case_.boundaries;
  const bool px = periodic(b.left);
  const bool py = periodic(b.bottom);
  const Index rows_y = py ? ny : ny + 1;
  const UFaceField& u = state_.u;
  const VFaceField& v = state_.v;
  const auto vf = [&](Index i, Index j) { return grid_.v_face(i, py ? wrap(j, ny) : j); };
  Stencil5System system{nx, rows_y, px, py,
                        std::vector<Stencil5>(static_cast<std::size_t>(nx * rows_y))};
  d_v = grid_.v_field(0.0);
  for (Index j = 0; j < rows_y; ++j) {
    for (Index i = 0; i < nx; ++i) {
      Stencil5& row = system.at(i, j);
      const VFaceIdx face = grid_.v_face(i, j);
      if (!py && (j == 0 || j == ny)) {
        row = Stencil5{1.0, 0.0, 0.0, 0.0, 0.0, v[face]};
        continue;
      }
      const Index js = py ? wrap(j - 1, ny) : j - 1;
      const Index jn = j;
      const double eps_s = eps_at(i, js);
      const double eps_n = eps_at(i, jn);
      const double eps_f = 0.5 * (eps_s + eps_n);
      const double eps_f_old = 0.5 * (eps_old_at(i, js) + eps_old_at(i, jn));
      const double eps_e = 0.25 * (eps_s + eps_n + eps_at(i + 1, js) + eps_at(i + 1, jn));
      const double eps_w = 0.25 * (eps_s + eps_n + eps_at(i - 1, js) + eps_at(i - 1, jn));
      const Index ie = px ? wrap(i + 1, nx) : i + 1;
      const double f_n = rho * eps_n * 0.5 * (v[face] + v[vf(i, j + 1)]) * dx;
      const double f_s = rho * eps_s * 0.5 * (v[vf(i, j - 1)] + v[face]) * dx;
      const double f_e =
          rho * eps_e * 0.5 * (u[grid_.u_face(ie, js)] + u[grid_.u_face(ie, jn)]) * dy;
      const double f_w = rho * eps_w * 0.5 * (u[grid_.u_face(i, js)] + u[grid_.u_face(i, jn)]) * dy;
      double a_e = upwind_plus(eps_e * mu * dy / dx, f_e);
      double a_w = upwind_minus(eps_w * mu * dy / dx, f_w);
      const double a_n = upwind_plus(eps_n * mu * dx / dy, f_n);
      const double a_s = upwind_minus(eps_s * mu * dx / dy, f_s);
      double neighbours_old = a_n * v_old_[vf(i, j + 1)] + a_s * v_old_[vf(i, j - 1)];
      double sum = a_n + a_s;
      double boundary = 0.0;
      const auto horizontal = [&](bool at_edge, const Boundary& side, double& a, double flux,
                                  double plus_sign, Index i_neighbour) {
        if (!at_edge || px) {
          const VFaceIdx other = grid_.v_face(px ? wrap(i_neighbour, nx) : i_neighbour, j);
          neighbours_old += a * v_old_[other];
          sum += a;
          return;
        }
        const std::optional<double> tangential = tangential_velocity(side);
        if (tangential) {
          const double wall = eps_f * mu * dy / (0.5 * dx) + std::max(-plus_sign * flux, 0.0);
          sum += wall;
          boundary += wall * *tangential;
          neighbours_old += wall * *tangential;
        }
        a = 0.0;
      };
      horizontal(i + 1 == nx, b.right, a_e, f_e, 1.0, i + 1);
      horizontal(i == 0, b.left, a_w, f_w, -1.0, i - 1);
      row.e = th * a_e;
      row.w = th * a_w;
      row.n = th * a_n;
      row.s = th * a_s;
      const double volume = dx * dy;
      const double transient = rho * eps_f * volume / dt;
      const double imbalance = f_e - f_w + f_n - f_s;
      double a_p = th * sum + transient + std::max(imbalance, 0.0) + sources_.v_implicit[face];
      double rhs = rho * eps_f_old * volume / dt * v_old_[face] +
                   std::max(-imbalance, 0.0) * v[face] + th * boundary +
                   (1.0 - th) * (neighbours_old - sum * v_old_[face]) -
                   eps_f * (state_.p[grid_.cell(i, jn)] - state_.p[grid_.cell(i, js)]) * dx +
                   eps_f * rho * case_.gravity_m_s2.y * volume + sources_.v_explicit[face];
      a_p /= alpha;
      rhs += (1.0 - alpha) * a_p * v[face];
      row.p = a_p;
      row.b = rhs;
      d_v[face] = eps_f * dx / a_p;
    }
  }
  std::vector<double> x(system.rows.size());
  for (Index j = 0; j < rows_y; ++j) {
    for (Index i = 0; i < nx; ++i)
      x[static_cast<std::size_t>(j * nx + i)] = v[grid_.v_face(i, j)];
  }
  solve_momentum(system, x);
  for (Index j = 0; j < rows_y; ++j) {
    for (Index i = 0; i < nx; ++i)
      state_.v[grid_.v_face(i, j)] = x[static_cast<std::size_t>(j * nx + i)];
  }
  if (py) {
    for (Index i = 0; i < nx; ++i)
      state_.v[grid_.v_face(i, ny)] = state_.v[grid_.v_face(i, 0)];
  }
}

double GasPhase::imbalance(Index i, Index j, double dt) const {
  const Index nx = grid_.nx();
  const Index ny = grid_.ny();
  const bool px = periodic(case_.boundaries.left);
  const bool py = periodic(case_.boundaries.bottom);
  const UFaceIdx east = grid_.u_face(px ? wrap(i + 1, nx) : i + 1, j);
  const VFaceIdx north = grid_.v_face(i, py ? wrap(j + 1, ny) : j + 1);
  const double eps_p = eps_at(i, j);
  const double divergence = (0.5 * (eps_p + eps_at(i + 1, j)) * state_.u[east] -
                             0.5 * (eps_p + eps_at(i - 1, j)) * state_.u[grid_.u_face(i, j)]) *
                                grid_.dy() +
                            (0.5 * (eps_p + eps_at(i, j + 1)) * state_.v[north] -
                             0.5 * (eps_p + eps_at(i, j - 1)) * state_.v[grid_.v_face(i, j)]) *
                                grid_.dx();
  return (eps_p - state_.eps_old[grid_.cell(i, j)]) * grid_.dx() * grid_.dy() / dt + divergence;
}

double GasPhase::continuity_residual(double dt) const {
  double worst = 0.0;
  for (Index j = 0; j < grid_.ny(); ++j) {
    for (Index i = 0; i < grid_.nx(); ++i)
      worst = std::max(worst, std::fabs(imbalance(i, j, dt)));
  }
  return worst / (u_ref_ * grid_.dx());
}

double GasPhase::correct(double dt, const UFaceField& d_u, const VFaceField& d_v,
                         bool refactorize) {
  const Index nx = grid_.nx();
  const Index ny = grid_.ny();
  const double dx = grid_.dx();
  const double dy = grid_.dy();
  const Boundaries& b = case_.boundaries;
  const bool px = periodic(b.left);
  const bool py = periodic(b.bottom);
  const auto ue = [&](Index i, Index j) { return grid_.u_face(px ? wrap(i, nx) : i, j); };
  const auto vn = [&](Index i, Index j) { return grid_.v_face(i, py ? wrap(j, ny) : j); };
  Stencil5System system{nx, ny, px, py, std::vector<Stencil5>(static_cast<std::size_t>(nx * ny))};
  double worst = 0.0;
  for (Index j = 0; j < ny; ++j) {
    for (Index i = 0; i < nx; ++i) {
      const double eps_p = eps_at(i, j);
      const double eps_e = 0.5 * (eps_p + eps_at(i + 1, j));
      const double eps_w = 0.5 * (eps_p + eps_at(i - 1, j));
      const double eps_n = 0.5 * (eps_p + eps_at(i, j + 1));
      const double eps_s = 0.5 * (eps_p + eps_at(i, j - 1));
      Stencil5& row = system.at(i, j);
      row.e = eps_e * d_u[ue(i + 1, j)] * dy;
      row.w = eps_w * d_u[ue(i, j)] * dy;
      row.n = eps_n * d_v[vn(i, j + 1)] * dx;
      row.s = eps_s * d_v[vn(i, j)] * dx;
      row.p = row.e + row.w + row.n + row.s;
      row.b = -imbalance(i, j, dt);
      if (!(std::fabs(row.b) <= worst)) {
        worst = std::fabs(row.b);
        worst_cell_ = {i, j};
      }
      if (row.p == 0.0) row.p = 1.0;
    }
  }
  // The correction is determined up to a constant: fix it in the first cell.
  pin_to_zero(system, 0, 0);
  std::vector<double> correction(system.rows.size(), 0.0);
  if (refactorize) pressure_solver_.factorize(system);
  const LinearSolveReport solved = pressure_solver_.solve(system, correction);
  if (!solved.converged) {
    throw SimulationError("gas solver: the pressure correction could not be factorised at step " +
                          std::to_string(steps_ + 1) + " (residual " +
                          std::to_string(solved.residual) + "); lower time.dt_s");
  }
  const auto pc = [&](Index i, Index j) {
    return correction[static_cast<std::size_t>(j * nx + i)];
  };
  const double alpha_p = gas_.solver.pressure_relaxation;
  for (Index j = 0; j < ny; ++j) {
    for (Index i = 0; i < nx; ++i)
      state_.p[grid_.cell(i, j)] += alpha_p * pc(i, j);
  }
  for (Index j = 0; j < ny; ++j) {
    for (Index i = (px ? 0 : 1); i < nx; ++i) {
      state_.u[grid_.u_face(i, j)] += d_u[grid_.u_face(i, j)] * (pc(wrap(i - 1, nx), j) - pc(i, j));
    }
    if (px) state_.u[grid_.u_face(nx, j)] = state_.u[grid_.u_face(0, j)];
  }
  for (Index i = 0; i < nx; ++i) {
    for (Index j = (py ? 0 : 1); j < ny; ++j) {
      state_.v[grid_.v_face(i, j)] += d_v[grid_.v_face(i, j)] * (pc(i, wrap(j - 1, ny)) - pc(i, j));
    }
    if (py) state_.v[grid_.v_face(i, ny)] = state_.v[grid_.v_face(i, 0)];
  }
  return worst / (u_ref_ * dx);
}

GasStepReport GasPhase::step(double dt) {
  GasStepReport report;
  u_old_ = state_.u;
  v_old_ = state_.v;
  apply_boundary_velocities();
  balance_outflow(dt);
  // The velocity-correction coefficients d = A / a_P of the first iteration serve the whole
  // step: a_P is dominated by the transient term rho dx dy / dt, so d hardly changes between
  // iterations, and the converged state (p' = 0) does not depend on d. So the pressure
  // correction's matrix is factorised once per step; later iterations only substitute.
  UFaceField d_u;
  VFaceField d_v;
  UFaceField d_u_later;
  VFaceField d_v_later;
  const double tolerance = gas_.solver.simple_tolerance;
  // Converged when continuity holds before the correction and the velocities no longer change
  // from one iteration to the next (under-relaxation slows them down), both over U_ref.
  double change = 0.0;
  for (std::int64_t k = 0; k < gas_.solver.max_simple_iterations; ++k) {
    const UFaceField u_before = state_.u;
    const VFaceField v_before = state_.v;
    const bool first = k == 0;
    solve_u(dt, first ? d_u : d_u_later);
    solve_v(dt, first ? d_v : d_v_later);
    apply_boundary_velocities();
    balance_outflow(dt);
    report.mass_residual = correct(dt, d_u, d_v, first);
    report.simple_iterations = static_cast<int>(k + 1);
    change = 0.0;
    for (std::size_t f = 0; f < u_before.size(); ++f) {
      change = std::max(change, std::fabs(state_.u.values()[f] - u_before.values()[f]));
    }
    for (std::size_t f = 0; f < v_before.size(); ++f) {
      change = std::max(change, std::fabs(state_.v.values()[f] - v_before.values()[f]));
    }
    change /= u_ref_;
    report.velocity_change = change;
    if (!std::isfinite(report.mass_residual) || !std::isfinite(change)) break;
    if (report.mass_residual < tolerance && change < tolerance) break;
  }
  if (!(report.mass_residual < tolerance && change < tolerance)) {
    std::ostringstream message;
    message << "gas solver: SIMPLE did not converge at step " << steps_ + 1
            << " (t = " << static_cast<double>(steps_ + 1) * dt << " s): mass residual "
            << report.mass_residual << " (largest in cell " << worst_cell_[0] << ", "
            << worst_cell_[1] << ") and velocity change " << change << " after "
            << report.simple_iterations << " iterations, above gas.solver.simple_tolerance ("
            << tolerance
            << "); lower time.dt_s or the relaxation factors, or raise "
               "gas.solver.max_simple_iterations";
    throw SimulationError(message.str());
  }
  report.continuity_residual = continuity_residual(dt);
  state_.eps_old = state_.eps;
  ++steps_;
  return report;
}

template <typename Archive, typename Phase>
void GasPhase::transfer(Archive& archive, Phase& phase) {
  archive.values(phase.state_.u.values());
  archive.values(phase.state_.v.values());
  archive.values(phase.state_.p.values());
  archive.values(phase.state_.eps.values());
  archive.values(phase.state_.eps_old.values());
  archive.value(phase.steps_);
}

void GasPhase::save(BinaryWriter& out) const {
  transfer(out, *this);
}

void GasPhase::restore(BinaryReader& in) {
  transfer(in, *this);
}

}  // namespace riser
