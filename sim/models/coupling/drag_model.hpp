#pragma once

// Gas drag on a particle (paper eqs 13-16, Wen and Yu 1966 with the Schiller-Naumann drag
// coefficient as the paper's Rowe and Henwood form), and its integration over a time step.

#include <cmath>
#include <numbers>

#include "sim/core/branch_free_math.hpp"

namespace riser {

struct GasProperties {
  double density_kg_m3 = 0.0;
  double viscosity_pa_s = 0.0;
};

// Particle Reynolds number Re = eps rho_g |u - v| d / mu_g (eq 16).
inline double particle_reynolds(double eps, double slip_speed_m_s, double diameter_m,
                                const GasProperties& gas) {
  return eps * gas.density_kg_m3 * slip_speed_m_s * diameter_m / gas.viscosity_pa_s;
}

// C_d |u - v| (m/s) for an isolated sphere (eq 15), finite as the slip goes to zero where C_d
// alone is not: 24 mu / (eps rho d) (1 + 0.15 Re^0.687) below Re = 1000, 0.44 |u - v| above.
// Written as a select, with the branch-free power, so that a loop over particles vectorises.
inline double drag_coefficient_times_slip(double eps, double slip_speed_m_s, double diameter_m,
                                          const GasProperties& gas) {
  const double re = particle_reynolds(eps, slip_speed_m_s, diameter_m, gas);
  const double schiller_naumann = 24.0 * gas.viscosity_pa_s /
                                  (eps * gas.density_kg_m3 * diameter_m) *
                                  (1.0 + 0.15 * power_of_nonnegative(re, 0.687));
  return re >= 1000.0 ? 0.44 * slip_speed_m_s : schiller_naumann;
}

// The exponent the drag's porosity function takes. Eq 13 with Wen and Yu's n (4.7) is the whole
// fluid force on a particle in a suspension, drag and buoyancy together (Richardson-Zaki:
// U = u_t eps^n balances the buoyant weight). When the particles also take their share of the
// pressure gradient (the force of eq 12), that share is the buoyancy, and the drag alone is
// eps^(1-n) times the isolated drag at the superficial slip: exponent n - 1 (Gidaspow 1994,
// Multiphase Flow and Fluidization, ch. 2, model A against model B).
inline double drag_porosity_exponent(double porosity_exponent, bool pressure_gradient_force) {
  return pressure_gradient_force ? porosity_exponent - 1.0 : porosity_exponent;
}

// eps^(1-n): the Wen and Yu porosity function eps^(2-n) (eq 13) over the 1/eps that
// C_d |u - v| carries at low Reynolds numbers, a property of the cell: the stages take it once
// per cell, not once per particle.
inline double drag_porosity_factor(double eps, double porosity_exponent) {
  return std::pow(eps, 1.0 - porosity_exponent);
}

// Drag per unit slip velocity, F_d / (u - v) (kg/s) of eqs 13-15, pi/8 d^2 C_d eps^(2-n)
// rho_g |u - v|, with `porosity_factor` eps^(1-n) given. Below Re = 1000 it is the Stokes drag
// times Schiller and Naumann's correction, 3 pi mu d eps^(1-n) (1 + 0.15 Re^0.687) (the same
// product with C_d = 24 / Re (1 + 0.15 Re^0.687)); above, pi/8 d^2 rho eps^(2-n) 0.44 |u - v|.
// Written without a division per particle and as a select, so that a loop over particles
// vectorises.
inline double drag_per_slip_with(double eps, double porosity_factor, double slip_speed_m_s,
                                 double diameter_m, const GasProperties& gas) {
  const double re =
      eps * slip_speed_m_s * diameter_m * (gas.density_kg_m3 / gas.viscosity_pa_s);  // eq 16
  const double viscous = 3.0 * std::numbers::pi * gas.viscosity_pa_s * diameter_m *
                         porosity_factor * (1.0 + 0.15 * power_of_nonnegative(re, 0.687));
  const double inertial = std::numbers::pi / 8.0 * 0.44 * gas.density_kg_m3 * diameter_m *
                          diameter_m * eps * porosity_factor * slip_speed_m_s;
  return re >= 1000.0 ? inertial : viscous;
}

inline double drag_per_slip(double eps, double slip_speed_m_s, double diameter_m,
                            double porosity_exponent, const GasProperties& gas) {
  return drag_per_slip_with(eps, drag_porosity_factor(eps, porosity_exponent), slip_speed_m_s,
                            diameter_m, gas);
}

// The velocity change over dt under drag and a uniform acceleration g, with the relaxation time
// tau = m / drag_per_slip frozen over the step: dv/dt = (u - v) / tau + g, solved exactly, so
// the update is stable for any dt / tau. The drag part of the change is linear in the gas
// velocity u: dv_drag = gain (u - v0) + lag g, with gain = 1 - exp(-dt/tau) and
// lag = tau gain - dt (<= 0: the slip that gravity adds within the step).
struct DragUpdate {
  double gain = 0.0;
  double lag_s = 0.0;
};

// The update for a step short against the relaxation time, given h = dt / tau below
// kShortDragStep: h - gain = h^2 (1/2 - h/6 + h^2/24 - h^3/120), to h^6 / 720 < 1.4e-21, exact
// in double precision and for the small h of a riser (dt / tau ~ 1e-4) cheaper than expm1; the
// lag tau (gain - h) is then -dt h (1/2 - h/6 + ...), without a division.
inline constexpr double kShortDragStep = 1e-3;
inline DragUpdate short_step_drag_update(double step_over_relaxation_time, double dt_s) {
  const double h = step_over_relaxation_time;
  const double series = 0.5 - h * (1.0 / 6.0 - h * (1.0 / 24.0 - h / 120.0));
  return {h - h * h * series, -dt_s * h * series};
}

inline DragUpdate exponential_drag_update(double relaxation_time_s, double dt_s) {
  const double h = dt_s / relaxation_time_s;
  if (h < kShortDragStep) return short_step_drag_update(h, dt_s);
  const double gain = -std::expm1(-h);
  return {gain, -relaxation_time_s * (h - gain)};
}

}  // namespace riser
