// Five-point solvers (sim/gas/linear_solvers.cpp): both recover a known solution of a
// diffusion-like system (diagonally dominant, a_P = sum a_nb + a_P0, as the finite-volume
// equations of Patankar 1980 with a transient term), walled and periodic.

#include "sim/gas/linear_solvers.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/core/rng.hpp"

namespace riser {
namespace {

struct Problem {
  Stencil5System system;
  std::vector<double> exact;
};

// Random positive neighbour coefficients (zero across non-periodic edges), a transient term of
// `transient` times the neighbour sum, and b chosen so that `exact` solves the system.
Problem make_problem(std::int32_t nx, std::int32_t ny, bool px, bool py, double transient) {
  Problem problem;
  Stencil5System& a = problem.system;
  a.nx = nx;
  a.ny = ny;
  a.periodic_x = px;
  a.periodic_y = py;
  a.rows.resize(static_cast<std::size_t>(nx * ny));
  Rng rng(static_cast<std::uint64_t>(nx * 1000 + ny), 0);
  problem.exact.resize(a.rows.size());
  for (double& value : problem.exact)
    value = rng.uniform(-1.0, 1.0);
  for (std::int32_t j = 0; j < ny; ++j) {
    for (std::int32_t i = 0; i < nx; ++i) {
      Stencil5& row = a.at(i, j);
      row.e = (i + 1 < nx || px) ? rng.uniform(0.5, 2.0) : 0.0;
      row.w = (i > 0 || px) ? rng.uniform(0.5, 2.0) : 0.0;
      row.n = (j + 1 < ny || py) ? rng.uniform(0.5, 2.0) : 0.0;
      row.s = (j > 0 || py) ? rng.uniform(0.5, 2.0) : 0.0;
      row.p = (row.e + row.w + row.n + row.s) * (1.0 + transient) + (transient == 0.0 ? 1.0 : 0.0);
    }
  }
  const auto at = [&](std::int32_t i, std::int32_t j) {
    i = (i + nx) % nx;
    j = (j + ny) % ny;
    return problem.exact[static_cast<std::size_t>(j * nx + i)];
  };
  for (std::int32_t j = 0; j < ny; ++j) {
    for (std::int32_t i = 0; i < nx; ++i) {
      Stencil5& row = a.at(i, j);
      row.b = row.p * at(i, j) - row.e * at(i + 1, j) - row.w * at(i - 1, j) -
              row.n * at(i, j + 1) - row.s * at(i, j - 1);
    }
  }
  return problem;
}

double max_error(const std::vector<double>& x, const std::vector<double>& exact) {
  double worst = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k)
    worst = std::max(worst, std::fabs(x[k] - exact[k]));
  return worst;
}

struct GridShape {
  std::int32_t nx, ny;
  bool px, py;
};

void PrintTo(const GridShape& g, std::ostream* out) {
  *out << g.nx << " x " << g.ny << (g.px ? " periodic x" : "") << (g.py ? " periodic y" : "");
}

class Stencil5Solvers : public testing::TestWithParam<GridShape> {};

TEST_P(Stencil5Solvers, DirectAndLineSolversRecoverTheKnownSolution) {
  const GridShape c = GetParam();
  const Problem problem = make_problem(c.nx, c.ny, c.px, c.py, 0.1);
  std::vector<double> direct(problem.exact.size(), 0.0);
  const LinearSolveReport lu = solve_stencil5(problem.system, direct, LinearSolver::sparse_lu);
  EXPECT_TRUE(lu.converged);
  EXPECT_LT(max_error(direct, problem.exact), 1e-12);
  std::vector<double> lines(problem.exact.size(), 0.0);
  const LinearSolveReport tdma =
      solve_stencil5(problem.system, lines, LinearSolver::line_tdma, 1e-13);
  EXPECT_TRUE(tdma.converged) << tdma.residual;
  EXPECT_LT(max_error(lines, problem.exact), 1e-10);
  EXPECT_LT(stencil5_residual(problem.system, lines), 1e-13);
}

INSTANTIATE_TEST_SUITE_P(
    Grids, Stencil5Solvers,
    testing::Values(GridShape{22, 44, false, false}, GridShape{16, 8, true, false},
                    GridShape{8, 16, false, true}, GridShape{12, 12, true, true},
                    GridShape{1, 30, false, false}, GridShape{30, 1, false, false}));

TEST(Stencil5Solvers, LineSolverReportsWhenItStopsShort) {
  const Problem problem = make_problem(40, 40, false, false, 0.0);
  std::vector<double> x(problem.exact.size(), 0.0);
  const LinearSolveReport report =
      solve_stencil5(problem.system, x, LinearSolver::line_tdma, 1e-14, 2);
  EXPECT_EQ(report.iterations, 2);
  EXPECT_FALSE(report.converged);
  EXPECT_GT(report.residual, 1e-14);
}

}  // namespace
}  // namespace riser
