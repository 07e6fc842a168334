// Five-point solvers (sim/gas/linear_solvers.cpp): they recover a known solution of a
// diffusion-like system (diagonally dominant, a_P = sum a_nb + a_P0, as the finite-volume
// equations of Patankar 1980 with a transient term), walled and periodic; the symmetric solver
// also the pinned Poisson problem of the SIMPLE pressure correction.

#include "sim/gas/linear_solvers.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>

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

// A symmetric system: each face's coefficient is shared by the cells on its two sides. Without
// a transient term (the pressure correction's Poisson operator) it is singular until a cell is
// pinned.
Stencil5System symmetric_system(std::int32_t nx, std::int32_t ny, bool px, bool py,
                                double transient) {
  Stencil5System a{nx, ny, px, py, std::vector<Stencil5>(static_cast<std::size_t>(nx * ny))};
  Rng rng(static_cast<std::uint64_t>(nx * 7 + ny), 1);
  for (std::int32_t j = 0; j < ny; ++j) {
    for (std::int32_t i = 0; i < nx; ++i) {
      if (i + 1 < nx || (px && nx > 1)) {
        const double face = rng.uniform(0.5, 2.0);
        a.at(i, j).e = face;
        a.at((i + 1) % nx, j).w = face;
      }
      if (j + 1 < ny || (py && ny > 1)) {
        const double face = rng.uniform(0.5, 2.0);
        a.at(i, j).n = face;
        a.at(i, (j + 1) % ny).s = face;
      }
    }
  }
  for (Stencil5& row : a.rows) {
    row.p = (row.e + row.w + row.n + row.s) * (1.0 + transient);
    row.b = rng.uniform(-1.0, 1.0);
  }
  return a;
}

class SymmetricSolver : public testing::TestWithParam<GridShape> {};

TEST_P(SymmetricSolver, AgreesWithTheSparseLuOnThePinnedPoissonProblem) {
  const GridShape c = GetParam();
  Stencil5System a = symmetric_system(c.nx, c.ny, c.px, c.py, 0.0);
  // b must sum to zero for the singular operator; pinning a cell makes it regular anyway.
  pin_to_zero(a, c.nx / 2, c.ny / 2);
  std::vector<double> lu(a.rows.size(), 0.0);
  ASSERT_TRUE(solve_stencil5(a, lu, LinearSolver::sparse_lu).converged);
  SymmetricStencil5Solver solver;
  ASSERT_TRUE(solver.factorize(a));
  std::vector<double> ldlt(a.rows.size(), 0.0);
  const LinearSolveReport report = solver.solve(a, ldlt);
  EXPECT_TRUE(report.converged);
  EXPECT_LT(report.residual, 1e-12);
  EXPECT_LT(max_error(ldlt, lu), 1e-9);
  EXPECT_EQ(ldlt[static_cast<std::size_t>((c.ny / 2) * c.nx + c.nx / 2)], 0.0);
}

INSTANTIATE_TEST_SUITE_P(Grids, SymmetricSolver,
                         testing::Values(GridShape{22, 44, false, false},
                                         GridShape{16, 8, true, false},
                                         GridShape{8, 16, false, true},
                                         GridShape{12, 12, true, true},
                                         GridShape{1, 30, false, false}));

TEST(SymmetricSolver, PinningKeepsTheSystemSymmetric) {
  Stencil5System a = symmetric_system(6, 5, true, false, 0.0);
  pin_to_zero(a, 0, 2);
  for (std::int32_t j = 0; j < a.ny; ++j) {
    for (std::int32_t i = 0; i < a.nx; ++i) {
      EXPECT_EQ(a.at(i, j).e, a.at((i + 1) % a.nx, j).w) << i << " " << j;
      if (j + 1 < a.ny) {
        EXPECT_EQ(a.at(i, j).n, a.at(i, j + 1).s) << i << " " << j;
      }
    }
  }
  EXPECT_EQ(a.at(5, 2).e, 0.0);  // the periodic neighbour across x = 0
  EXPECT_EQ(a.at(0, 2).p, 1.0);
}

TEST(SymmetricSolver, KeepsOneFactorisationForManyRightHandSidesAndFollowsAShapeChange) {
  SymmetricStencil5Solver solver;
  for (const auto& [nx, ny] : {std::pair{10, 20}, std::pair{20, 10}}) {
    Stencil5System a = symmetric_system(nx, ny, false, false, 0.05);
    ASSERT_TRUE(solver.factorize(a));
    for (int k = 0; k < 3; ++k) {
      Rng rng(static_cast<std::uint64_t>(k), 2);
      for (Stencil5& row : a.rows)
        row.b = rng.uniform(-1.0, 1.0);
      std::vector<double> ldlt(a.rows.size(), 0.0);
      std::vector<double> lu(a.rows.size(), 0.0);
      EXPECT_TRUE(solver.solve(a, ldlt).converged);
      solve_stencil5(a, lu, LinearSolver::sparse_lu);
      EXPECT_LT(max_error(ldlt, lu), 1e-10) << nx << " x " << ny << " right-hand side " << k;
    }
  }
}

// The pressure correction's matrix drifts by a fraction of a percent per step; `drift` scales
// every face coefficient of `a` by 1 + drift u, u uniform in [-1, 1], keeping it symmetric.
void drift_coefficients(Stencil5System& a, double drift, std::uint64_t seed) {
  Rng rng(seed, 3);
  for (std::int32_t j = 0; j < a.ny; ++j) {
    for (std::int32_t i = 0; i < a.nx; ++i) {
      if (i + 1 < a.nx) {
        const double factor = 1.0 + drift * rng.uniform(-1.0, 1.0);
        a.at(i, j).e *= factor;
        a.at(i + 1, j).w *= factor;
      }
      if (j + 1 < a.ny) {
        const double factor = 1.0 + drift * rng.uniform(-1.0, 1.0);
        a.at(i, j).n *= factor;
        a.at(i, j + 1).s *= factor;
      }
    }
  }
  for (Stencil5& row : a.rows)
    row.p = (row.e + row.w + row.n + row.s) * 1.05;
}

TEST(SymmetricSolver, AnOlderFactorStillSolvesToTheToleranceInAFewIterations) {
  Stencil5System a = symmetric_system(22, 44, false, false, 0.05);
  SymmetricStencil5Solver solver;
  solver.update(a);
  drift_coefficients(a, 0.01, 1);
  solver.update(a);  // a new factor does not pay yet: the old one preconditions
  EXPECT_EQ(solver.factorizations(), 1);
  std::vector<double> cg(a.rows.size(), 0.0);
  const LinearSolveReport report = solver.solve(a, cg);
  std::vector<double> lu(a.rows.size(), 0.0);
  solve_stencil5(a, lu, LinearSolver::sparse_lu);
  EXPECT_TRUE(report.converged);
  EXPECT_GT(report.iterations, 1);
  EXPECT_LE(report.iterations, 8);
  EXPECT_LT(max_error(cg, lu), 1e-9);
}

TEST(SymmetricSolver, FactorisesAgainWhenTheIterationsHaveCostAFactorisation) {
  // A matrix drifting by 1% per update: the factor ages, its solves take more iterations, and a
  // new factor is made once their extra iterations add up to its price, so that over many
  // updates there are several factorisations but far fewer than updates.
  Stencil5System a = symmetric_system(22, 44, false, false, 0.05);
  SymmetricStencil5Solver solver;
  int most_iterations = 0;
  for (std::uint64_t step = 0; step < 200; ++step) {
    drift_coefficients(a, 0.01, step);
    solver.update(a);
    std::vector<double> x(a.rows.size(), 0.0);
    const LinearSolveReport report = solver.solve(a, x);
    ASSERT_TRUE(report.converged) << step;
    most_iterations = std::max(most_iterations, report.iterations);
  }
  EXPECT_GT(solver.factorizations(), 5);
  EXPECT_LT(solver.factorizations(), 150);
  EXPECT_LE(most_iterations, SymmetricStencil5Solver::kMaxIterations);
}

TEST(SymmetricSolver, ARestoredSolverSolvesBitForBitAsTheOneItWasSavedFrom) {
  Stencil5System a = symmetric_system(22, 44, false, false, 0.05);
  SymmetricStencil5Solver original;
  original.update(a);
  BinaryWriter out;
  original.save(out);
  SymmetricStencil5Solver restored;
  BinaryReader in(out.bytes());
  restored.restore(in);
  drift_coefficients(a, 0.01, 8);
  original.update(a);
  restored.update(a);
  std::vector<double> x_original(a.rows.size(), 0.0);
  std::vector<double> x_restored(a.rows.size(), 0.0);
  const LinearSolveReport first = original.solve(a, x_original);
  const LinearSolveReport second = restored.solve(a, x_restored);
  EXPECT_GT(first.iterations, 1);  // the old factor, on both sides
  EXPECT_EQ(first.iterations, second.iterations);
  EXPECT_EQ(x_original, x_restored);
}

TEST(SymmetricSolver, RefusesAnIndefiniteSystemAndSaysSoOnSolve) {
  Stencil5System a = symmetric_system(4, 4, false, false, 0.0);
  for (Stencil5& row : a.rows)
    row.p = -row.p;  // negative definite: LDLT factorises it, so make one pivot zero instead
  a.at(0, 0) = Stencil5{0.0, 0.0, 0.0, 0.0, 0.0, 1.0};
  a.at(1, 0).w = 0.0;
  a.at(0, 1).s = 0.0;
  SymmetricStencil5Solver solver;
  EXPECT_FALSE(solver.factorize(a));
  std::vector<double> x(a.rows.size(), 0.0);
  EXPECT_FALSE(solver.solve(a, x).converged);
}

}  // namespace
}  // namespace riser
