#include "sim/gas/gas_solver.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "sim/core/parallel_chunks.hpp"
#include "sim/core/simulation_error.hpp"
#include "sim/gas/boundary_faces.hpp"
#include "sim/models/boundary/inflow_profile.hpp"

namespace riser {
namespace {

using Index = std::int32_t;

StaggeredGrid grid_of(const Case& c) {
  const Gas& gas = c.gas.value();
  return StaggeredGrid(static_cast<Index>(gas.grid.nx), static_cast<Index>(gas.grid.ny),
                       c.domain.width_m, c.domain.height_m,
                       c.boundaries.left.kind == BoundaryKind::periodic,
                       c.boundaries.bottom.kind == BoundaryKind::periodic);
}

// The largest boundary or initial gas speed, 1 m/s if all are zero: the scale of the residuals.
double reference_speed(const Case& c) {
  double speed = norm(c.gas->initial_velocity_m_s);
  for (const Side side : kAllSides) {
    const Boundary& b = c.boundaries[side];
    speed = std::max(speed, std::fabs(b.wall_tangential_velocity_m_s));
    if (b.kind == BoundaryKind::velocity_inlet) {
      const bool horizontal = side == Side::bottom || side == Side::top;
      const double length = horizontal ? c.domain.width_m : c.domain.height_m;
      speed = std::max(speed, std::fabs(inflow_volume_rate(b, length) / length));
    }
  }
  return speed > 0.0 ? speed : 1.0;
}

void check_momentum_solve(const LinearSolveReport& report) {
  if (report.converged) return;
  throw SimulationError("gas solver: a momentum system did not converge in " +
                        std::to_string(report.iterations) + " line-TDMA sweeps (residual " +
                        std::to_string(report.residual) + "); lower time.dt_s");
}

}  // namespace

GasSolver::GasSolver(const Case& c, int threads)
    : case_(c),
      gas_(c.gas.value()),
      grid_(grid_of(c)),
      u_equation_(grid_),
      v_equation_(grid_),
      pressure_(grid_),
      threads_(threads) {
  state_.u = grid_.u_field(gas_.initial_velocity_m_s.x);
  state_.v = grid_.v_field(gas_.initial_velocity_m_s.y);
  state_.p = grid_.cell_field(0.0);
  state_.eps = grid_.cell_field(1.0);
  state_.eps_old = grid_.cell_field(1.0);
  sources_ = {grid_.u_field(), grid_.u_field(), grid_.v_field(), grid_.v_field()};
  u_old_ = state_.u;
  v_old_ = state_.v;
  u_previous_ = state_.u;
  v_previous_ = state_.v;
  u_ref_ = reference_speed(c);
  impose_boundary_velocities(c.time.dt_s);
}

void GasSolver::steer(const Boundaries& next) {
  for (const Side side : kAllSides) {
    Boundary& mine = case_.boundaries[side];
    if (mine.kind != BoundaryKind::velocity_inlet) continue;
    mine.inflow_velocity_m_s = next[side].inflow_velocity_m_s;
    mine.inflow_profile = next[side].inflow_profile;
  }
  u_ref_ = reference_speed(case_);
}

double GasSolver::net_inflow() const {
  double inflow = 0.0;
  for_each_boundary_face(grid_, case_.boundaries, state_.eps, state_.u, state_.v,
                         [&inflow](const BoundaryFace& f, double velocity, double) {
                           inflow += f.inward * f.eps * velocity * f.length_m;
                         });
  return inflow;
}

double GasSolver::inlet_inflow() const {
  double inflow = 0.0;
  for_each_boundary_face(grid_, case_.boundaries, state_.eps, state_.u, state_.v,
                         [&inflow](const BoundaryFace& f, double velocity, double) {
                           if (f.side.kind == BoundaryKind::velocity_inlet)
                             inflow += f.inward * f.eps * velocity * f.length_m;
                         });
  return inflow;
}

void GasSolver::apply_boundary_velocities() {
  // Normal velocity on a side: walls 0, inlets their superficial inflow over eps, outlets zero
  // gradient (balanced afterwards).
  for_each_boundary_face(grid_, case_.boundaries, state_.eps, state_.u, state_.v,
                         [](const BoundaryFace& f, double& velocity, double inner) {
                           switch (f.side.kind) {
                             case BoundaryKind::wall:
                               velocity = 0.0;
                               break;
                             case BoundaryKind::velocity_inlet:
                               velocity = f.inward * inflow_velocity_at(f.side, f.along_m) / f.eps;
                               break;
                             case BoundaryKind::outlet:
                               velocity = inner;
                               break;
                             case BoundaryKind::periodic:
                               break;
                           }
                         });
}

void GasSolver::balance_outflow(double dt) {
  // What flows in, less what the changing porosity stores, leaves through the outlets.
  double stored = 0.0;
  for (std::size_t k = 0; k < state_.eps.size(); ++k)
    stored += state_.eps.values()[k] - state_.eps_old.values()[k];
  stored *= grid_.dx() * grid_.dy() / dt;
  double inflow = 0.0;
  double outflow = 0.0;
  double outlet_span = 0.0;  // sum of eps times face length over outlet faces
  for_each_boundary_face(grid_, case_.boundaries, state_.eps, state_.u, state_.v,
                         [&](const BoundaryFace& f, double velocity, double) {
                           const double span = f.eps * f.length_m;
                           if (f.side.kind == BoundaryKind::outlet) {
                             outflow -= f.inward * velocity * span;
                             outlet_span += span;
                           } else {
                             inflow += f.inward * velocity * span;
                           }
                         });
  if (outlet_span == 0.0) return;
  const double required = inflow - stored;
  // Scale the extrapolated outflow to the required one; spread it evenly if there is none.
  const bool scale = outflow > 1e-9 * u_ref_ * outlet_span;
  const double factor = scale ? required / outflow : 0.0;
  const double uniform = required / outlet_span;
  for_each_boundary_face(grid_, case_.boundaries, state_.eps, state_.u, state_.v,
                         [&](const BoundaryFace& f, double& velocity, double) {
                           if (f.side.kind != BoundaryKind::outlet) return;
                           velocity = scale ? velocity * factor : -f.inward * uniform;
                         });
}

void GasSolver::impose_boundary_velocities(double dt) {
  apply_boundary_velocities();
  balance_outflow(dt);
}

MomentumSettings GasSolver::momentum_settings() const {
  const GasSolverSettings& solver = gas_.solver;
  const bool piso = solver.algorithm == PressureVelocityAlgorithm::piso;
  return MomentumSettings{
      .boundaries = &case_.boundaries,
      .density_kg_m3 = gas_.density_kg_m3,
      .viscosity_pa_s = gas_.viscosity_pa_s,
      .theta = solver.time_scheme == TimeScheme::crank_nicolson ? 0.5 : 1.0,
      // PISO does not iterate, so it has nothing to under-relax.
      .relaxation = piso ? 1.0 : solver.velocity_relaxation,
      .gravity_m_s2 = case_.gravity_m_s2,
      .convection = solver.convection,
      .consistent_correction = solver.algorithm == PressureVelocityAlgorithm::simplec,
      .full_pressure_gradient = case_.coupling.gas_pressure_gradient == GasPressureGradient::grad_p,
  };
}

void GasSolver::predict_velocities(double dt, bool update_d) {
  const MomentumSettings settings = momentum_settings();
  const double tolerance = gas_.solver.linear_relative_tolerance;
  // Both components are assembled from the same iterate before either is solved.
  parallel_pair(
      threads_,
      [&] {
        u_equation_.assemble(settings,
                             {state_.u, u_old_, state_.v, sources_.u_explicit, sources_.u_implicit},
                             state_, dt, update_d);
      },
      [&] {
        v_equation_.assemble(settings,
                             {state_.v, v_old_, state_.u, sources_.v_explicit, sources_.v_implicit},
                             state_, dt, update_d);
      });
  LinearSolveReport u_solve;
  LinearSolveReport v_solve;
  parallel_pair(
      threads_, [&] { u_solve = u_equation_.solve(state_.u, tolerance); },
      [&] { v_solve = v_equation_.solve(state_.v, tolerance); });
  check_momentum_solve(u_solve);
  check_momentum_solve(v_solve);
}

PressureCorrectionReport GasSolver::correct_pressure(double dt, double relaxation,
                                                     bool refactorize) {
  impose_boundary_velocities(dt);
  const PressureCorrectionReport report =
      pressure_.correct(state_, u_equation_.d(), v_equation_.d(), dt, relaxation, refactorize);
  worst_cell_ = report.largest_at;
  if (!report.solved) {
    throw SimulationError("gas solver: the pressure correction could not be factorised at step " +
                          std::to_string(steps_ + 1) + " (residual " +
                          std::to_string(report.residual) + "); lower time.dt_s");
  }
  return report;
}

double GasSolver::largest_change(const UFaceField& u_before, const VFaceField& v_before) const {
  double change = 0.0;
  for (std::size_t f = 0; f < u_before.size(); ++f)
    change = std::max(change, std::fabs(state_.u.values()[f] - u_before.values()[f]));
  for (std::size_t f = 0; f < v_before.size(); ++f)
    change = std::max(change, std::fabs(state_.v.values()[f] - v_before.values()[f]));
  return change / u_ref_;
}

double GasSolver::continuity_residual(double dt) const {
  double worst = 0.0;
  for (Index j = 0; j < grid_.ny(); ++j) {
    for (Index i = 0; i < grid_.nx(); ++i)
      worst = std::max(worst, std::fabs(cell_mass_imbalance(grid_, state_, i, j, dt)));
  }
  return worst / (u_ref_ * grid_.dx());
}

GasStepReport GasSolver::step(double dt) {
  GasStepReport report;
  u_old_ = state_.u;
  v_old_ = state_.v;
  u_equation_.prepare(state_);
  v_equation_.prepare(state_);
  impose_boundary_velocities(dt);
  if (gas_.solver.algorithm == PressureVelocityAlgorithm::piso) {
    run_piso(dt, report);
  } else {
    run_simple(dt, report);
  }
  report.continuity_residual = continuity_residual(dt);
  state_.eps_old = state_.eps;
  ++steps_;
  return report;
}

template <typename Archive, typename Phase>
void GasSolver::transfer(Archive& archive, Phase& phase) {
  archive.values(phase.state_.u.values());
  archive.values(phase.state_.v.values());
  archive.values(phase.state_.p.values());
  archive.values(phase.state_.eps.values());
  archive.values(phase.state_.eps_old.values());
  archive.value(phase.steps_);
}

void GasSolver::save(BinaryWriter& out) const {
  transfer(out, *this);
  pressure_.save(out);
}

void GasSolver::restore(BinaryReader& in) {
  transfer(in, *this);
  pressure_.restore(in);
}

}  // namespace riser
