// The gas phase (sim/gas/gas_solver.cpp) under each pressure-velocity algorithm: plane Poiseuille
// flow against the analytic profile at second order in the grid, the lid-driven cavity against
// Ghia, Ghia and Shin (1982), second order in time for Crank-Nicolson, mass balance cell by cell,
// the empty riser; PISO against SIMPLE on a transient; the van Leer scheme against upwind.

#include "sim/gas/gas_solver.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <sstream>
#include <string>
#include <utility>

#include "sim/accuracy/scenes.hpp"
#include "sim/case/case_error.hpp"
#include "sim/core/simulation_error.hpp"
#include "tests/support/scene.hpp"

namespace riser {
namespace {

// Steady channel flow driven by a body force g along periodic x between walls at y = 0 and h:
// u(y) = g y (h - y) / (2 nu). Returns the largest error of u over the channel, over u_max.
// PISO, made for small steps, takes steps of 0.05 s (diffusion numbers nu dt / dy^2 of 2 to 8)
// where SIMPLE takes the preset's 1 s, over the same 600 s (90 diffusion times h^2 / nu).
double poiseuille_error(int ny, const std::string& algorithm) {
  const Case c = test::preset_case("poiseuille_channel",
                                   R"({"gas": {"grid": {"ny": )" + std::to_string(ny) +
                                       R"(}, "solver": {"algorithm": ")" + algorithm + R"("}}})");
  const double dt = algorithm == "piso" ? 0.05 : c.time.dt_s;
  GasSolver solver(c);
  for (int k = 0; k < static_cast<int>(std::lround(600.0 / dt)); ++k)
    solver.step(dt);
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

// The tests every pressure-velocity algorithm must pass.
class GasAlgorithm : public testing::TestWithParam<std::string> {
 protected:
  // A merge patch member choosing the algorithm, to add to the gas.solver object of a patch.
  std::string algorithm() const { return R"("algorithm": ")" + GetParam() + R"(")"; }
};

INSTANTIATE_TEST_SUITE_P(Algorithms, GasAlgorithm, testing::Values("simple", "simplec", "piso"));

// The order in the grid is the spatial discretisation's, which the algorithms share: SIMPLE,
// the cheapest at steady state, shows it; every algorithm then meets the profile on one grid.
TEST(GasSolver, PoiseuilleProfileConvergesAtSecondOrderInTheGrid) {
  const double coarse = poiseuille_error(8, "simple");
  const double medium = poiseuille_error(16, "simple");
  const double fine = poiseuille_error(32, "simple");
  // Halving the cells divides the error by about 4 (order 2); ask for at least 3.
  EXPECT_GT(coarse / medium, 3.0) << coarse << " " << medium;
  EXPECT_GT(medium / fine, 3.0) << medium << " " << fine;
  RecordProperty("poiseuille_errors", std::to_string(coarse) + " " + std::to_string(medium) + " " +
                                          std::to_string(fine));
}

TEST_P(GasAlgorithm, PoiseuilleProfileMatchesOnSixteenCells) {
  // 0.0038 of the centreline velocity at 16 cells for SIMPLE (docs/speed-vs-error/report.md).
  EXPECT_LT(poiseuille_error(16, GetParam()), 0.01);
}

TEST_P(GasAlgorithm, LidDrivenCavityAtRe100MatchesGhia) {
  // 32 x 32 cells, first-order upwind, run 30 s (30 lid passages) to steady state. PISO takes
  // steps of 0.05 s (lid Courant number 1.6), where SIMPLE takes 0.2 s: at 0.2 s the impulsive
  // start of the lid is more than ten correctors can follow, and PISO refuses the first step.
  const double dt = GetParam() == "piso" ? 0.05 : 0.2;
  const Case c = test::preset_case("lid_driven_cavity", R"({"gas": {"grid": {"nx": 32, "ny": 32},
      "solver": {"max_simple_iterations": 500, )" + algorithm() +
                                                            R"(}}, "time": {"dt_s": )" +
                                                            spec::format_number(dt) + "}}");
  GasSolver gas(c);
  for (int k = 0; k < static_cast<int>(std::lround(30.0 / dt)); ++k)
    gas.step(dt);
  // Ghia, Ghia and Shin (1982), Re = 100 (sim/accuracy/references.hpp); the lid moves at 1 m/s.
  const GhiaDeviation deviation = ghia_deviation(gas, c, ghia_re100());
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
double channel_start_up(double dt, const std::string& scheme,
                        const std::string& algorithm = "simple", int piso_correctors = 2) {
  const Case c = test::preset_case(
      "poiseuille_channel", R"({"gas": {"solver": {"time_scheme": ")" + scheme +
                                R"(", "algorithm": ")" + algorithm + R"(", "piso_correctors": )" +
                                std::to_string(piso_correctors) + R"(, "simple_tolerance": 1e-10,
                                       "max_simple_iterations": 500}}})");
  GasSolver gas(c);
  const int steps = static_cast<int>(std::lround(0.2 / dt));
  for (int k = 0; k < steps; ++k)
    gas.step(dt);
  return gas.state().u[gas.grid().u_face(0, gas.grid().ny() / 2)];
}

TEST_P(GasAlgorithm, CrankNicolsonIsSecondOrderInTimeImplicitEulerFirst) {
  // Against a run with a 16 times smaller step, halving dt divides the error by about 4 with
  // Crank-Nicolson and by about 2 with implicit Euler (the paper uses Crank-Nicolson). With two
  // correctors PISO's own splitting error is as large as implicit Euler's at these steps and
  // blurs its order (measured ratio 1.5); four correctors leave the time scheme's error alone.
  const int correctors = GetParam() == "piso" ? 4 : 2;
  for (const auto& [scheme, ratio] :
       {std::pair{"crank_nicolson", 3.0}, std::pair{"implicit_euler", 1.7}}) {
    const double reference = channel_start_up(0.05 / 16.0, scheme, GetParam(), correctors);
    const double coarse =
        std::fabs(channel_start_up(0.05, scheme, GetParam(), correctors) - reference);
    const double fine =
        std::fabs(channel_start_up(0.025, scheme, GetParam(), correctors) - reference);
    EXPECT_GT(coarse / fine, ratio) << scheme << ": " << coarse << " " << fine;
    RecordProperty(std::string("start_up_error_ratio_") + scheme, std::to_string(coarse / fine));
  }
}

TEST(GasSolver, VanLeerCavityAtRe400ApproachesGhiaOnRefinementAndBeatsUpwind) {
  // At Re = 400 the cell Reynolds number is 12 on 32 x 32 and 6 on 64 x 64, where upwind's
  // numerical viscosity dominates; the bounded second-order scheme must be closer to the
  // published tables than upwind on the same grid, and its deviation must fall on refinement.
  const double upwind_32 = cavity_re400_deviation(32, "upwind");
  const double van_leer_32 = cavity_re400_deviation(32, "van_leer");
  const double van_leer_64 = cavity_re400_deviation(64, "van_leer");
  RecordProperty("re400_deviation_upwind32_vanleer32_vanleer64",
                 std::to_string(upwind_32) + " " + std::to_string(van_leer_32) + " " +
                     std::to_string(van_leer_64));
  EXPECT_LT(van_leer_32, 0.7 * upwind_32) << upwind_32 << " " << van_leer_32;
  EXPECT_LT(van_leer_64, 0.6 * van_leer_32) << van_leer_32 << " " << van_leer_64;
}

TEST(GasSolver, PisoAgreesWithSimpleOnTheChannelStartUp) {
  // The channel starting from rest: the centreline velocity after 0.2 s by PISO (two
  // correctors, no outer iterations) and by SIMPLE converged to 1e-10, at the same step, with
  // Crank-Nicolson. PISO's splitting error vanishes with dt, at an order that grows with the
  // correctors (Issa 1986): measured 3.0e-6 of the velocity at dt = 0.025 s and 2.3e-8 at
  // 0.0125 s. Asked: within 1e-4 at 0.025 s, and at least 4 times closer (second order) at
  // 0.0125 s.
  const auto difference = [](double dt) {
    const double simple = channel_start_up(dt, "crank_nicolson", "simple");
    const double piso = channel_start_up(dt, "crank_nicolson", "piso");
    return std::fabs(piso - simple) / std::fabs(simple);
  };
  const double coarse = difference(0.025);
  const double fine = difference(0.0125);
  EXPECT_LT(coarse, 1e-4);
  EXPECT_GT(coarse / fine, 4.0) << coarse << " " << fine;
  RecordProperty("piso_simple_relative_difference",
                 (std::ostringstream() << coarse << " " << fine).str());
}

// The channel on 32 cells across at dt = 1 s (diffusion numbers nu dt / dy^2 up to about 150):
// far beyond the steps PISO is made for. Two correctors a step settle on a steady state that is
// not Poiseuille's; correctors added while the splitting residual is above the tolerance give
// Poiseuille's. Returns the largest |u - exact| and |v| over u_max after 600 s, and the mean
// correctors per step.
struct GuardedChannel {
  double u_error = 0.0;
  double v_largest = 0.0;
  double mean_correctors = 0.0;
};
GuardedChannel channel_at_large_steps(const std::string& solver_members) {
  const Case c = test::preset_case(
      "poiseuille_channel",
      R"({"gas": {"grid": {"ny": 32}, "solver": {"algorithm": "piso")" + solver_members + "}}}");
  GasSolver gas(c);
  constexpr int kSteps = 600;
  GuardedChannel result;
  for (int k = 0; k < kSteps; ++k)
    result.mean_correctors += gas.step(1.0).pressure_corrections / static_cast<double>(kSteps);
  const double h = c.domain.height_m;
  const double nu = c.gas->viscosity_pa_s / c.gas->density_kg_m3;
  const double g = c.gravity_m_s2.x;
  const double u_max = g * h * h / (8.0 * nu);
  const StaggeredGrid& grid = gas.grid();
  for (std::int32_t j = 0; j < grid.ny(); ++j) {
    const double y = (j + 0.5) * grid.dy();
    const double exact = g * y * (h - y) / (2.0 * nu);
    for (std::int32_t i = 0; i < grid.nx(); ++i) {
      result.u_error =
          std::max(result.u_error, std::fabs(gas.state().u[grid.u_face(i, j)] - exact) / u_max);
      result.v_largest =
          std::max(result.v_largest, std::fabs(gas.state().v[grid.v_face(i, j)]) / u_max);
    }
  }
  return result;
}

TEST(GasSolver, PisoAddsCorrectorsWhereTwoLeaveTheMomentumEquationUnsolved) {
  // Measured, as parts of u_max: with the default tolerance (1e-4), 2.24 correctors a step, a u
  // error of 1.4e-3 against SIMPLE's 9.8e-4 at the same step (the discretisation's own on 32
  // cells) and v of 1.2e-4; with the tolerance at its loosest (0.1), a u error of 0.42 and v of
  // 0.11. Asked: u within SIMPLE's error + 1e-3 and v below 1e-3, against an error above 0.05.
  const GuardedChannel guarded = channel_at_large_steps("");
  const double simple_error = poiseuille_error(32, "simple");
  EXPECT_LT(guarded.u_error, simple_error + 1e-3) << simple_error;
  EXPECT_LT(guarded.v_largest, 1e-3);
  EXPECT_GT(guarded.mean_correctors, 2.0);
  const GuardedChannel loose = channel_at_large_steps(R"(, "piso_tolerance": 0.1)");
  EXPECT_GT(std::max(loose.u_error, loose.v_largest), 0.05);
  RecordProperty("guarded_u_error_v_correctors_simple_u_error",
                 (std::ostringstream() << guarded.u_error << " " << guarded.v_largest << " "
                                       << guarded.mean_correctors << " " << simple_error)
                     .str());
  RecordProperty("loose_u_error_v",
                 (std::ostringstream() << loose.u_error << " " << loose.v_largest).str());
}

TEST(GasSolver, PisoStepThatCannotMeetItsToleranceFailsNamingTheSettings) {
  const Case c = test::preset_case("poiseuille_channel", R"({"gas": {"grid": {"ny": 32},
      "solver": {"algorithm": "piso", "max_piso_correctors": 2}}})");
  GasSolver gas(c);
  try {
    for (int k = 0; k < 600; ++k)
      gas.step(1.0);
    FAIL() << "every step was accepted";
  } catch (const SimulationError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("gas.solver.piso_tolerance"), std::string::npos) << message;
    EXPECT_NE(message.find("gas.solver.max_piso_correctors (2)"), std::string::npos) << message;
  }
}

TEST(GasSolver, PisoSplittingResidualFallsWithEachCorrectorAtSmallSteps) {
  // The channel start-up at dt = 1 ms with Crank-Nicolson (diffusion numbers up to 0.04): each
  // corrector removes most of what the last one left. Measured worst over the 0.2 s: 1.2e-9,
  // 2.7e-11 and 9e-13 for 2, 3 and 4 correctors; asked: below 1e-7, then at least 10 times less
  // with each corrector.
  const auto largest_residual = [](int correctors) {
    const Case c = test::preset_case(
        "poiseuille_channel",
        R"({"gas": {"solver": {"algorithm": "piso", "time_scheme": "crank_nicolson", "piso_correctors": )" +
            std::to_string(correctors) + "}}}");
    GasSolver gas(c);
    double largest = 0.0;
    for (int k = 0; k < 200; ++k) {
      const GasStepReport report = gas.step(1e-3);
      EXPECT_EQ(report.pressure_corrections, correctors);
      largest = std::max(largest, report.momentum_residual);
    }
    return largest;
  };
  const double two = largest_residual(2);
  const double three = largest_residual(3);
  const double four = largest_residual(4);
  EXPECT_LT(two, 1e-7);
  EXPECT_LT(three, 0.1 * two);
  EXPECT_LT(four, 0.1 * three);
  RecordProperty("splitting_residual_2_3_4_correctors",
                 (std::ostringstream() << two << " " << three << " " << four).str());
}

TEST_P(GasAlgorithm, UniformPorosityLeavesTheChannelFlowUnchanged) {
  // Every term of eqs 17-18 carries eps, so a uniform eps cancels.
  const Case c =
      test::preset_case("poiseuille_channel", R"({"gas": {"solver": {)" + algorithm() + "}}}");
  GasSolver clear(c);
  GasSolver porous(c);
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

TEST_P(GasAlgorithm, EmptyRiserKeepsOutflowEqualToInflow) {
  // The paper's riser without particles (Table 1 gas, 6.5 m/s, 22 x 44): 200 steps of 5e-5 s
  // here; tests labelled long run the full second.
  const Case c = test::preset_case("empty_riser", R"({"gas": {"solver": {)" + algorithm() + "}}}");
  GasSolver gas(c);
  const double inflow = 6.5 * c.domain.width_m;
  for (int k = 0; k < 200; ++k) {
    const GasStepReport report = gas.step(c.time.dt_s);
    ASSERT_LT(std::fabs(gas.net_inflow()), 1e-12 * inflow) << "step " << k;
    ASSERT_LT(report.continuity_residual, 1e-9) << "step " << k;
    ASSERT_LE(report.outer_iterations, c.gas->solver.max_simple_iterations);
  }
  // Plug flow develops wall layers: the centreline speeds up, nothing reverses at the inlet.
  const StaggeredGrid& grid = gas.grid();
  const double centre = gas.state().v[grid.v_face(grid.nx() / 2, grid.ny() / 2)];
  EXPECT_GT(centre, 6.5);
  EXPECT_LT(centre, 1.5 * 6.5);
}

TEST_P(GasAlgorithm, ChangingPorosityBalancesMassInEveryCell) {
  // A porosity wave travelling through a closed box: its total is constant (a whole period of
  // sin across the box), so no gas leaves, but it must flow out of the cells that fill and into
  // those that empty, cell by cell (eq 17 with d(eps)/dt), to solver precision.
  const Case c = test::preset_case("lid_driven_cavity", R"({"gas": {"grid": {"nx": 16, "ny": 16},
              "solver": {"max_simple_iterations": 500, )" + algorithm() +
                                                            R"(}},
      "boundaries": {"top": {"kind": "wall", "tangential_velocity_m_s": 0}},
      "time": {"dt_s": 0.01}})");
  GasSolver gas(c);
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
  GasSolver gas(c);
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
