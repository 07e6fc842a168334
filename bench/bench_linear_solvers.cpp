// The five-point solvers on the pressure-correction-like systems of the riser grids
// (22 x 44 of the paper, and refined by 2, 4, 8): an isotropic diffusion operator with the
// cell aspect ratio of the riser (dx = 3.2 mm, dy = 8.6 mm) and a weak diagonal, solved to a
// relative residual of 1e-10 from zero. This is the measurement behind the gas solver's choice.

#include <benchmark/benchmark.h>

#include "sim/core/rng.hpp"
#include "sim/gas/linear_solvers.hpp"

namespace {

riser::Stencil5System riser_system(std::int32_t refine) {
  riser::Stencil5System a;
  a.nx = 22 * refine;
  a.ny = 44 * refine;
  a.rows.resize(static_cast<std::size_t>(a.nx * a.ny));
  const double dx = 0.07 / a.nx;
  const double dy = 0.378 / a.ny;
  riser::Rng rng(1, 0);
  for (std::int32_t j = 0; j < a.ny; ++j) {
    for (std::int32_t i = 0; i < a.nx; ++i) {
      riser::Stencil5& row = a.at(i, j);
      row.e = i + 1 < a.nx ? dy / dx : 0.0;
      row.w = i > 0 ? dy / dx : 0.0;
      row.n = j + 1 < a.ny ? dx / dy : 0.0;
      row.s = j > 0 ? dx / dy : 0.0;
      row.p = (row.e + row.w + row.n + row.s) * (1.0 + 1e-3);
      row.b = rng.uniform(-1.0, 1.0);
    }
  }
  return a;
}

void solve(benchmark::State& state, riser::LinearSolver solver) {
  const riser::Stencil5System system = riser_system(static_cast<std::int32_t>(state.range(0)));
  riser::LinearSolveReport report;
  for (auto _ : state) {
    std::vector<double> x(system.rows.size(), 0.0);
    report = riser::solve_stencil5(system, x, solver, 1e-10, 100000);
    benchmark::DoNotOptimize(x);
  }
  state.counters["cells"] = static_cast<double>(system.rows.size());
  state.counters["sweeps"] = report.iterations;
  state.counters["residual"] = report.residual;
}

void BM_SparseLu(benchmark::State& state) {
  solve(state, riser::LinearSolver::sparse_lu);
}
void BM_LineTdma(benchmark::State& state) {
  solve(state, riser::LinearSolver::line_tdma);
}
// The symmetric solver as the SIMPLE pressure correction uses it: one numeric factorisation per
// time step (the ordering is made once per grid), then one substitution per SIMPLE iteration.
void BM_SymmetricLdltFactorizeAndSolve(benchmark::State& state) {
  const riser::Stencil5System system = riser_system(static_cast<std::int32_t>(state.range(0)));
  riser::SymmetricStencil5Solver solver;
  for (auto _ : state) {
    std::vector<double> x(system.rows.size(), 0.0);
    solver.factorize(system);
    benchmark::DoNotOptimize(solver.solve(system, x));
  }
  state.counters["cells"] = static_cast<double>(system.rows.size());
}
void BM_SymmetricLdltSolve(benchmark::State& state) {
  const riser::Stencil5System system = riser_system(static_cast<std::int32_t>(state.range(0)));
  riser::SymmetricStencil5Solver solver;
  solver.factorize(system);
  for (auto _ : state) {
    std::vector<double> x(system.rows.size(), 0.0);
    benchmark::DoNotOptimize(solver.solve(system, x));
  }
  state.counters["cells"] = static_cast<double>(system.rows.size());
}
BENCHMARK(BM_SparseLu)->Arg(1)->Arg(2)->Arg(4)->Arg(8)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SymmetricLdltFactorizeAndSolve)
    ->Arg(1)
    ->Arg(2)
    ->Arg(4)
    ->Arg(8)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SymmetricLdltSolve)->Arg(1)->Arg(2)->Arg(4)->Arg(8)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LineTdma)->Arg(1)->Arg(2)->Arg(4)->Unit(benchmark::kMillisecond);

}  // namespace
