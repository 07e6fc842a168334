// Cost of reading a case: riserd parses and validates every submitted case on its request
// thread, so this bounds how many submissions per second one thread can take.
#include <benchmark/benchmark.h>

#include <string>

#include <random>
#include <vector>

#include "sim/case/case_json.hpp"
#include "sim/case/presets.hpp"
#include "sim/particles/overlap_check.hpp"

namespace {

void parse_preset(benchmark::State& state, std::string_view name) {
  const riser::Preset* preset = riser::find_preset(name);
  if (preset == nullptr) {
    state.SkipWithError("preset missing");
    return;
  }
  for (auto _ : state) {
    riser::CaseParseResult result = riser::parse_case(preset->json);
    benchmark::DoNotOptimize(result);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(preset->json.size()));
}

void BM_ParseReferenceCase(benchmark::State& state) {
  parse_preset(state, "inelastic");
}
BENCHMARK(BM_ParseReferenceCase);

// 10 explicit particles: the overlap check of explicit lists is in the loop.
void BM_ParseBouncingColumn(benchmark::State& state) {
  parse_preset(state, "bouncing_column");
}
BENCHMARK(BM_ParseBouncingColumn);

void BM_WriteResolvedReferenceCase(benchmark::State& state) {
  const riser::CaseParseResult parsed = riser::parse_case(riser::find_preset("inelastic")->json);
  for (auto _ : state) {
    std::string text = riser::write_case_json(*parsed.value);
    benchmark::DoNotOptimize(text);
  }
}
BENCHMARK(BM_WriteResolvedReferenceCase);

void BM_Schema(benchmark::State& state) {
  for (auto _ : state) {
    std::string schema = riser::case_json_schema();
    benchmark::DoNotOptimize(schema);
  }
}
BENCHMARK(BM_Schema);

// The overlap check of explicit particle lists, in a square and in a tall one-cell-wide column
// (the shape of a riser): both should cost about N log N.
void overlap_check(benchmark::State& state, double width, double height) {
  const auto count = static_cast<std::size_t>(state.range(0));
  std::mt19937_64 random(1);
  std::uniform_real_distribution<double> x(0.0, width);
  std::uniform_real_distribution<double> y(0.0, height);
  std::vector<riser::Vec2> centres(count);
  for (riser::Vec2& c : centres)
    c = {x(random), y(random)};
  const std::vector<double> radii(count, 1e-6);
  for (auto _ : state) {
    auto overlaps = riser::find_overlaps(centres, radii, {width, height, false, false});
    benchmark::DoNotOptimize(overlaps);
  }
  state.SetComplexityN(state.range(0));
}
void BM_OverlapCheckSquare(benchmark::State& state) {
  overlap_check(state, 1.0, 1.0);
}
BENCHMARK(BM_OverlapCheckSquare)->RangeMultiplier(10)->Range(1000, 100000)->Complexity();
void BM_OverlapCheckColumn(benchmark::State& state) {
  overlap_check(state, 3e-6, 1.0);
}
BENCHMARK(BM_OverlapCheckColumn)->RangeMultiplier(10)->Range(1000, 100000)->Complexity();

}  // namespace
