// SIMPLE (Patankar and Spalding 1972) and SIMPLEC (Van Doormaal and Raithby 1984) as the outer
// iteration of one gas step: momentum predictor, pressure correction, velocity correction,
// repeated until continuity holds and the velocities stop changing. SIMPLEC differs only in the
// velocity-correction coefficient d (MomentumSettings::consistent_correction), which the
// momentum equations compute.

#include <cmath>
#include <sstream>

#include "sim/core/simulation_error.hpp"
#include "sim/gas/gas_solver.hpp"

namespace riser {

void GasSolver::run_simple(double dt, GasStepReport& report) {
  // The velocity-correction coefficients d of the first iteration serve the whole step: a_P is
  // dominated by the transient term rho dx dy / dt, so d hardly changes between iterations, and
  // the converged state (p' = 0) does not depend on d. So the pressure correction's matrix is
  // factorised once per step; later iterations only substitute.
  const double tolerance = gas_.solver.simple_tolerance;
  // Converged when continuity holds before the correction and the velocities no longer change
  // from one iteration to the next (under-relaxation slows them down), both over U_ref.
  double change = 0.0;
  for (std::int64_t k = 0; k < gas_.solver.max_simple_iterations; ++k) {
    u_previous_ = state_.u;
    v_previous_ = state_.v;
    const bool first = k == 0;
    predict_velocities(dt, first);
    report.mass_residual =
        correct_pressure(dt, gas_.solver.pressure_relaxation, first).largest_imbalance /
        (u_ref_ * grid_.dx());
    report.outer_iterations = static_cast<int>(k + 1);
    report.pressure_corrections = report.outer_iterations;
    change = largest_change(u_previous_, v_previous_);
    report.velocity_change = change;
    if (!std::isfinite(report.mass_residual) || !std::isfinite(change)) break;
    if (report.mass_residual < tolerance && change < tolerance) return;
  }
  std::ostringstream message;
  message << "gas solver: SIMPLE did not converge at step " << steps_ + 1
          << " (t = " << static_cast<double>(steps_ + 1) * dt << " s): mass residual "
          << report.mass_residual << " (largest in cell " << worst_cell_[0] << ", "
          << worst_cell_[1] << ") and velocity change " << change << " after "
          << report.outer_iterations << " iterations, above gas.solver.simple_tolerance ("
          << tolerance
          << "); lower time.dt_s or the relaxation factors, or raise "
             "gas.solver.max_simple_iterations";
  throw SimulationError(message.str());
}

}  // namespace riser
