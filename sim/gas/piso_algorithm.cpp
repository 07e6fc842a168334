// PISO (Issa 1986) for one gas step: a momentum predictor and pressure correctors, without outer
// iterations.

#include <algorithm>
#include <cmath>
#include <sstream>

#include "sim/core/simulation_error.hpp"
#include "sim/gas/gas_solver.hpp"

namespace riser {

double GasSolver::piso_momentum_residual() {
  double fastest = 0.0;
  for (const double u : state_.u.values())
    fastest = std::max(fastest, std::fabs(u));
  for (const double v : state_.v.values())
    fastest = std::max(fastest, std::fabs(v));
  return std::max(u_equation_.largest_neighbour_share(state_.u, u_previous_),
                  v_equation_.largest_neighbour_share(state_.v, v_previous_)) /
         (fastest > 0.0 ? fastest : u_ref_);
}

void GasSolver::run_piso(double dt, GasStepReport& report) {
  // Issa (1986): a momentum predictor with the pressure of the last step, then correctors that
  // each restore continuity exactly. The first neglects the neighbours' share of the velocity
  // correction (as SIMPLE does); each later one adds the share of the previous corrector's
  // change, sum a_nb (u^(m) - u^(m-1))_nb / a_P, and corrects again with the same d and matrix.
  // The share a further corrector would add is what the correctors have left unsolved of the
  // momentum equations: the step's splitting residual. At small steps it falls fast with each
  // corrector; at large ones two correctors can leave the flow on a state that is steady but not
  // a solution (the channel at diffusion numbers up to 600), so correctors are added while it is
  // above the tolerance, and a step that ends above it fails.
  const GasSolverSettings& solver = gas_.solver;
  predict_velocities(dt, true);
  report.outer_iterations = 1;
  u_previous_ = state_.u;
  v_previous_ = state_.v;
  for (std::int64_t m = 0; m < solver.max_piso_correctors; ++m) {
    if (m > 0) {
      u_equation_.add_neighbour_share(state_.u, u_previous_);
      v_equation_.add_neighbour_share(state_.v, v_previous_);
    }
    report.mass_residual =
        correct_pressure(dt, 1.0, m == 0).largest_imbalance / (u_ref_ * grid_.dx());
    report.pressure_corrections = static_cast<int>(m + 1);
    if (m + 1 < solver.piso_correctors) continue;
    report.momentum_residual = piso_momentum_residual();
    if (!(report.momentum_residual > solver.piso_tolerance)) break;
  }
  report.velocity_change = largest_change(u_previous_, v_previous_);
  std::ostringstream message;
  message << "gas solver: PISO at step " << steps_ + 1
          << " (t = " << static_cast<double>(steps_ + 1) * dt << " s) ";
  if (!std::isfinite(report.mass_residual) || !std::isfinite(report.velocity_change) ||
      !std::isfinite(report.momentum_residual)) {
    message << "produced a value that is not finite; lower time.dt_s or use "
               "gas.solver.algorithm simple";
    throw SimulationError(message.str());
  }
  if (report.momentum_residual > solver.piso_tolerance) {
    message << "left a momentum residual of " << report.momentum_residual
            << " after gas.solver.max_piso_correctors (" << solver.max_piso_correctors
            << ") correctors, above gas.solver.piso_tolerance (" << solver.piso_tolerance
            << "); lower time.dt_s, raise gas.solver.max_piso_correctors or use "
               "gas.solver.algorithm simple";
    throw SimulationError(message.str());
  }
}

}  // namespace riser
