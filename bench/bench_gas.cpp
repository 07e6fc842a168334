// Cost of one gas step for the empty riser of the paper (7 cm x 37.8 cm, 6.5 m/s of the gas of
// Table 1, dt = 5e-5 s) on 22 x 44 cells and refined by 2, 4, 8 and 10 (up to 220 x 440, 96 800
// cells), after 5 steps from rest, timed over 40 steps (10 on the two finest grids, so that the
// pressure solver's factor lives as long as it would in a run), for each gas.solver.algorithm
// (second argument: 0 simple, the paper's, to the case's tolerance; 1 simplec; 2 piso). Counters:
// outer iterations per step and cells; bench/fit_exponent.py fits the cost exponent against the
// cells.

#include <benchmark/benchmark.h>

#include <string>

#include "sim/case/case_json.hpp"
#include "sim/case/presets.hpp"
#include "sim/gas/gas_solver.hpp"

namespace {

void BM_EmptyRiserGasStep(benchmark::State& state) {
  static const char* const kAlgorithms[] = {"simple", "simplec", "piso"};
  const std::int64_t refine = state.range(0);
  const std::string algorithm = kAlgorithms[state.range(1)];
  const std::string patch =
      R"({"gas": {"grid": {"nx": )" + std::to_string(22 * refine) + R"(, "ny": )" +
      std::to_string(44 * refine) + R"(}, "solver": {"max_simple_iterations": 1000)" +
      (algorithm == "simple" ? std::string() : R"(, "algorithm": ")" + algorithm + "\"") + "}}}";
  const riser::CaseParseResult parsed =
      riser::parse_case(riser::merge_patch(riser::find_preset("empty_riser")->json, patch));
  if (!parsed.ok()) {
    state.SkipWithError(("this build has no gas.solver.algorithm " + algorithm).c_str());
    return;
  }
  riser::GasSolver gas(*parsed.value);
  const double dt = parsed.value->time.dt_s;
  for (int k = 0; k < 5; ++k)
    gas.step(dt);  // past the impulsive start
  double iterations = 0.0;
  for (auto _ : state)
    iterations += gas.step(dt).outer_iterations;
  state.counters["outer_iterations_per_step"] =
      iterations / static_cast<double>(state.iterations());
  state.counters["cells"] = static_cast<double>(gas.grid().cell_count());
  state.SetComplexityN(gas.grid().cell_count());
}
BENCHMARK(BM_EmptyRiserGasStep)
    ->ArgsProduct({{1, 2, 4}, {0, 1, 2}})
    ->Iterations(40)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EmptyRiserGasStep)
    ->ArgsProduct({{8, 10}, {0, 1, 2}})
    ->Iterations(10)
    ->Unit(benchmark::kMillisecond);

}  // namespace
