// Drag (sim/models/coupling/drag_model.hpp, paper eqs 13-16): the Stokes limit, the Newton
// regime, Schiller-Naumann terminal velocities of the paper's particles (as the paper reports them:
// 6.1 m/s sand, 6.8 m/s alumina), and the exponential update against the exact solution.

#include "sim/models/coupling/drag_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/models/feed/feed_rate.hpp"

namespace riser {
namespace {

constexpr GasProperties kTable1Gas{0.32, 4.552e-5};  // paper Table 1, 1123 K

TEST(DragModel, StokesLimitIsThreePiMuD) {
  const double d = 0.7e-3;
  const double expected = 3.0 * std::numbers::pi * kTable1Gas.viscosity_pa_s * d;
  EXPECT_NEAR(drag_per_slip(1.0, 0.0, d, 4.7, kTable1Gas), expected, 1e-15 * expected);
}

TEST(DragModel, NewtonRegimeAndContinuityAtReynolds1000) {
  const double d = 1e-3;
  const double speed_at_1000 = 1000.0 * kTable1Gas.viscosity_pa_s / (kTable1Gas.density_kg_m3 * d);
  EXPECT_DOUBLE_EQ(drag_coefficient_times_slip(1.0, 2.0 * speed_at_1000, d, kTable1Gas),
                   0.44 * 2.0 * speed_at_1000);
  // Schiller-Naumann gives 0.438 at Re = 1000: the switch to 0.44 jumps by less than 0.5%.
  const double below = drag_coefficient_times_slip(1.0, speed_at_1000 * (1 - 1e-9), d, kTable1Gas);
  const double above = drag_coefficient_times_slip(1.0, speed_at_1000, d, kTable1Gas);
  EXPECT_NEAR(below / above, 1.0, 5e-3);
}

TEST(DragModel, TheDivisionFreeFormIsEqs13To15ByWayOfTheDragCoefficient) {
  // pi/8 d^2 C_d |u - v| eps^(2-n) rho (eqs 13-14) against the Stokes-times-correction form the
  // particle loop evaluates, over Re from 1e-6 to beyond the switch at 1000: round-off apart.
  const double d = 0.7e-3;
  for (const double eps : {0.4, 0.7, 1.0}) {
    for (double slip = 1e-9; slip < 400.0; slip *= 1.7) {
      const double by_coefficient = std::numbers::pi / 8.0 * d * d *
                                    drag_coefficient_times_slip(eps, slip, d, kTable1Gas) *
                                    std::pow(eps, 2.0 - 4.7) * kTable1Gas.density_kg_m3;
      EXPECT_NEAR(drag_per_slip(eps, slip, d, 4.7, kTable1Gas) / by_coefficient, 1.0, 1e-13)
          << "eps " << eps << ", slip " << slip << " m/s";
    }
  }
}

TEST(DragModel, PorosityFactorIsEpsToTwoMinusN) {
  const double d = 0.7e-3;
  const double dense = drag_per_slip(0.5, 0.0, d, 4.7, kTable1Gas);
  const double dilute = drag_per_slip(1.0, 0.0, d, 4.7, kTable1Gas);
  // C_d |u - v| carries 1/eps at zero slip, so the ratio is eps^(1 - n).
  EXPECT_NEAR(dense / dilute, std::pow(0.5, 1.0 - 4.7), 1e-12 * dense / dilute);
}

// A homogeneous suspension in equilibrium (Richardson and Zaki 1954: superficial velocity
// U = u_t eps^n, slip U / eps) in the Stokes regime, where eq 13 with n is linear in the slip:
// with n the fluid force on a particle is its buoyant weight (drag and buoyancy together); with
// the particles' pressure-gradient force on, the drag alone takes n - 1 and is eps times that,
// the rest, (1 - eps) of the weight, being the particle's share of the pressure gradient
// (Gidaspow 1994, ch. 2). Stokes regime: 5 um particles in a water-like fluid (Re ~ 1e-4, where
// the Schiller-Naumann correction is 3e-4).
TEST(DragModel, WithThePressureGradientForceTheDragTakesExponentNMinusOne) {
  constexpr GasProperties viscous{1000.0, 1e-3};
  const double d = 5e-6;
  const double buoyant_weight = sphere_mass(d, 2650.0 - 1000.0) * 9.81;
  const double terminal = buoyant_weight / (3.0 * std::numbers::pi * viscous.viscosity_pa_s * d);
  for (const double eps : {0.45, 0.6, 0.8, 0.95}) {
    const double n = 4.65;  // Richardson-Zaki in the Stokes regime
    const double slip = terminal * std::pow(eps, n - 1.0);
    const double total =
        drag_per_slip(eps, slip, d, drag_porosity_exponent(n, false), viscous) * slip;
    const double drag_alone =
        drag_per_slip(eps, slip, d, drag_porosity_exponent(n, true), viscous) * slip;
    EXPECT_NEAR(total / buoyant_weight, 1.0, 1e-3) << eps;
    EXPECT_NEAR(drag_alone / total, eps, 1e-12) << eps;
  }
}

// Terminal velocity: m g = drag_per_slip(v) v, by bisection.
double terminal_velocity(double d, double rho_p) {
  const double weight = sphere_mass(d, rho_p) * 9.81;
  double low = 0.0;
  double high = 100.0;
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (low + high);
    (drag_per_slip(1.0, mid, d, 4.7, kTable1Gas) * mid < weight ? low : high) = mid;
  }
  return 0.5 * (low + high);
}

TEST(DragModel, TerminalVelocitiesOfThePapersParticles) {
  EXPECT_NEAR(terminal_velocity(0.7e-3, 2650.0), 6.09, 0.01);
  EXPECT_NEAR(terminal_velocity(1.2e-3, 1350.0), 6.80, 0.01);
}

// dv/dt = (u - v)/tau + g with constant tau: v(t) = u + g tau + (v0 - u - g tau) exp(-t/tau).
TEST(DragModel, ExponentialUpdateIsExactForAnyStepOverTau) {
  const double tau = 0.01;
  const double u = 3.0;
  const double g = -9.81;
  for (const double dt : {1e-6, 1e-4, 1e-2, 1.0, 100.0}) {
    double v = 0.5;
    for (int k = 0; k < 10; ++k) {
      const DragUpdate update = exponential_drag_update(tau, dt);
      v += update.gain * (u - v) + update.lag_s * g + g * dt;
    }
    const double exact = u + g * tau + (0.5 - u - g * tau) * std::exp(-10.0 * dt / tau);
    EXPECT_NEAR(v, exact, 1e-12 * (1.0 + std::fabs(exact))) << dt;
  }
}

TEST(DragModel, LagSeriesMeetsTheDirectFormAtItsSwitch) {
  const double tau = 1.0;
  const DragUpdate below = exponential_drag_update(tau, 1e-3 * (1 - 1e-12));
  const DragUpdate above = exponential_drag_update(tau, 1e-3);
  EXPECT_NEAR(below.lag_s / above.lag_s, 1.0, 1e-9);
  EXPECT_LT(above.lag_s, 0.0);
}

// Below h = dt / tau = 1e-3 the gain 1 - exp(-h) comes from its series, truncated after h^5:
// it must equal -expm1(-h) to round-off (two units in the last place) over the whole range.
TEST(DragModel, GainSeriesEqualsExpm1BelowItsSwitch) {
  for (double h = 1e-12; h < 1e-3; h *= 1.7) {
    const double gain = exponential_drag_update(1.0, h).gain;
    EXPECT_NEAR(gain, -std::expm1(-h), 4.5e-16 * gain) << h;
  }
}

}  // namespace
}  // namespace riser
