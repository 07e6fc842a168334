// The gas phase (sim/gas/gas_solver.cpp): plane Poiseuille flow against the analytic profile,
// with the error falling at second order as the grid is refined.

#include "sim/gas/gas_solver.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <string>
#include <utility>

#include "sim/accuracy/scenes.hpp"
#include "sim/core/simulation_error.hpp"
#include "tests/support/scene.hpp"

namespace riser {
namespace {

// Steady channel flow driven by a body force g along periodic x between walls at y = 0 and h:
// u(y) = g y (h - y) / (2 nu). Returns the largest error of u over the channel, over u_max.
double poiseuille_error(int ny) {
  const Case c = test::preset_case("poiseuille_channel",
                                   R"({"gas": {"grid": {"ny": )" + std::to_string(ny) + "}}}");
  GasPhase solver(c);
  for (int k = 0; k < 600; ++k)
    solver.step(c.time.dt_s);
  const double h = c.domain.height_m;
  const double nu = c.gas->viscosity_pa_s / c.gas->density_kg_m3;
  const double g = c.gravity_m_s2.x;
  const double u_max = g * h * h / (8.0 * nu);
  double worst = 0.0;
  const StaggeredGrid& grid = solver.grid();
  for (std::int32_t j = 0; j < grid.ny(); ++j) {
    const double y = (j + 0.5) * grid.dy();
    const double exact = g * y * (h - y) / (2.0 * nu);
    for (std::int32_t i = 0; i <= grid.nx(); ++i) {
      worst = std::max(worst, std::fabs(solver.state().u[grid.u_face(i, j)] - exact));
      EXPECT_NEAR(solver.state().v[grid.v_face(i % grid.nx(), j)], 0.0, 1e-9 * u_max);
    }
  }
  return worst / u_max;
}

TEST(GasSolver, PoiseuilleProfileConvergesAtSecondOrder) {
  const double coarse = poiseuille_error(8);
  const double medium = poiseuille_error(16);
  const double fine = poiseuille_error(32);
  EXPECT_LT(medium, 0.01);
  // Halving the cells divides the error by about 4 (order 2); ask for at least 3.
  EXPECT_GT(coarse / medium, 3.0) << coarse << " " << medium;
  EXPECT_GT(medium / fine, 3.0) << medium << " " << fine;
  RecordProperty("poiseuille_errors", std::to_string(coarse) + " " + std::to_string(medium) + " " +
                                          std::to_string(fine));
}

TEST(GasSolver, LidDrivenCavityAtRe100MatchesGhia) {
  // 32 x 32 cells, first-order upwind, run 30 s (30 lid passages) to steady state.
  const Case c = test::preset_case("lid_driven_cavity", R"({"gas": {"grid": {"nx": 32, "ny": 32},
      "solver": {"max_simple_iterations": 500}}, "time": {"dt_s": 0.2}})");
  GasPhase gas(c);
  for (int k = 0; k < 150; ++k)
    gas.step(c.time.dt_s);
  // Ghia, Ghia and Shin (1982), Re = 100 (sim/accuracy/scenes.hpp); the lid moves at 1 m/s.
  const GhiaDeviation deviation = ghia_deviation(gas, c);
  const double worst_u = deviation.u;
  const double worst_v = deviation.v;
  RecordProperty("ghia_worst_u", std::to_string(worst_u));
  RecordProperty("ghia_worst_v", std::to_string(worst_v));
  // Measured 0.022 U for u; first-order upwind on 32 x 32 is allowed 0.04 U on both lines.
  EXPECT_LT(worst_u, 0.04);
  EXPECT_LT(worst_v, 0.04);
}

// The start-up of the channel flow from rest over 0.2 s, as the centreline velocity, with time
// step dt and scheme `scheme`.
double channel_start_up(double dt, const char* scheme) {
  const Case c = test::preset_case("poiseuille_channel",
                                   std::string(R"({"gas": {"solver": {"time_scheme": ")") + scheme +
                                       R"(", "simple_tolerance": 1e-10,
                                       "max_simple_iterations": 500}}})");
  GasPhase gas(c);
  const int steps = static_cast<int>(std::lround(0.2 / dt));
  for (int k = 0; k < steps; ++k)
    gas.step(dt);
  return gas.state().u[gas.grid().u_face(0, gas.grid().ny() / 2)];
}

TEST(GasSolver, CrankNicolsonIsSecondOrderInTimeImplicitEulerFirst) {
  // Against a run with a 16 times smaller step, halving dt divides the error by about 4 with
  // Crank-Nicolson and by about 2 with implicit Euler (the paper uses Crank-Nicolson).
  for (const auto& [scheme, ratio] :
       {std::pair{"crank_nicolson", 3.0}, std::pair{"implicit_euler", 1.7}}) {
    const double reference = channel_start_up(0.05 / 16.0, scheme);
    const double coarse = std::fabs(channel_start_up(0.05, scheme) - reference);
    const double fine = std::fabs(channel_start_up(0.025, scheme) - reference);
    EXPECT_GT(coarse / fine, ratio) << scheme << ": " << coarse << " " << fine;
    RecordProperty(std::string("start_up_error_ratio_") + scheme, std::to_string(coarse / fine));
  }
}

TEST(GasSolver, UniformPorosityLeavesTheChannelFlowUnchanged) {
  // Every term of eqs 17-18 carries eps, so a uniform eps cancels.
  const Case c = test::preset_case("poiseuille_channel");
  GasPhase clear(c);
  GasPhase porous(c);
  for (double& eps : porous.state().eps.values())
    eps = 0.5;
  porous.state().eps_old = porous.state().eps;
  for (int k = 0; k < 100; ++k) {
    clear.step(c.time.dt_s);
    porous.step(c.time.dt_s);
  }
  const auto& a = clear.state().u.values();
  const auto& b = porous.state().u.values();
  for (std::size_t f = 0; f < a.size(); ++f)
    EXPECT_NEAR(a[f], b[f], 1e-9 * 0.01) << f;
}

TEST(GasSolver, EmptyRiserKeepsOutflowEqualToInflow) {
  // The paper's riser without particles (Table 1 gas, 6.5 m/s, 22 x 44): 200 steps of 5e-5 s
  // here; tests labelled long run the full second.
  const Case c = test::preset_case("empty_riser");
  GasPhase gas(c);
  const double inflow = 6.5 * c.domain.width_m;
  for (int k = 0; k < 200; ++k) {
    const GasStepReport report = gas.step(c.time.dt_s);
    ASSERT_LT(std::fabs(gas.net_inflow()), 1e-12 * inflow) << "step " << k;
    ASSERT_LT(report.continuity_residual, 1e-9) << "step " << k;
    ASSERT_LE(report.simple_iterations, c.gas->solver.max_simple_iterations);
  }
  // Plug flow develops wall layers: the centreline speeds up, nothing reverses at the inlet.
  const StaggeredGrid& grid = gas.grid();
  const double centre = gas.state().v[grid.v_face(grid.nx() / 2, grid.ny() / 2)];
  EXPECT_GT(centre, 6.5);
  EXPECT_LT(centre, 1.5 * 6.5);
}

TEST(GasSolver, ChangingPorosityBalancesMassInEveryCell) {
  // A porosity wave travelling through a closed box: its total is constant (a whole period of
  // sin across the box), so no gas leaves, but it must flow out of the cells that fill and into
  // those that empty, cell by cell (eq 17 with d(eps)/dt), to solver precision.
  const Case c = test::preset_case("lid_driven_cavity", R"({"gas": {"grid": {"nx": 16, "ny": 16},
              "solver": {"max_simple_iterations": 500}},
      "boundaries": {"top": {"kind": "wall", "tangential_velocity_m_s": 0}},
      "time": {"dt_s": 0.01}})");
  GasPhase gas(c);
  const StaggeredGrid& grid = gas.grid();
  const auto set_porosity = [&](int k) {
    for (std::int32_t j = 0; j < grid.ny(); ++j) {
      for (std::int32_t i = 0; i < grid.nx(); ++i) {
        const double x = (i + 0.5) / grid.nx();
        gas.state().eps[grid.cell(i, j)] =
            0.8 + 0.1 * std::sin(2.0 * 3.141592653589793 * x - 0.3 * k);
      }
    }
  };
  set_porosity(0);
  gas.state().eps_old = gas.state().eps;
  double largest_flow = 0.0;
  for (int k = 1; k <= 20; ++k) {
    set_porosity(k);
    const GasStepReport report = gas.step(c.time.dt_s);
    EXPECT_LT(report.continuity_residual, 1e-9) << "step " << k;
    for (const double u : gas.state().u.values())
      largest_flow = std::max(largest_flow, std::fabs(u));
  }
  EXPECT_GT(largest_flow, 1e-3);  // the wave does move gas
}

TEST(GasSolver, SimpleThatCannotConvergeIsAnErrorNamingTheStep) {
  const Case c = test::preset_case("empty_riser", R"({"gas": {"solver": {
      "max_simple_iterations": 1, "simple_tolerance": 1e-12}}})");
  GasPhase gas(c);
  try {
    gas.step(c.time.dt_s);
    FAIL() << "no error";
  } catch (const SimulationError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("SIMPLE did not converge at step 1"), std::string::npos) << message;
    EXPECT_NE(message.find("(largest in cell "), std::string::npos) << message;
    EXPECT_NE(message.find("gas.solver.max_simple_iterations"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace riser
