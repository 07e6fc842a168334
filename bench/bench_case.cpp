// Cost of reading a case: riserd parses and validates every submitted case on its request
// thread, so this bounds how many submissions per second one thread can take.
#include <benchmark/benchmark.h>

#include <string>

#include "sim/case/case_json.hpp"
#include "sim/case/presets.hpp"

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

}  // namespace
