// Cost of the coupled time step of the paper's reference case (preset inelastic): wall time per
// step and per stage, nanoseconds per particle per step of the particle stages, and the heap
// allocations and minor page faults of a step (a step should allocate nothing once its work
// arrays are sized).
//
// BM_ReferenceRiserStep/A/T: the reference case with gas.solver.algorithm A (0 simple, the
// paper's, 1 simplec, 2 piso) on T threads, run to 0.1 s (1300 particles in the riser), then
// timed over 200 steps; BM_ReferenceRiserStepUndisturbed the same with
// coupling.undisturbed_gas_velocity. BM_ParticleStages/N/T: the initial bed of the reference
// case with N particles of diameter 0.7 mm sqrt(748 / N) (the same area fraction), no feed, on
// the paper's grid, on T threads, after 5 steps, timed over 20. BM_SleepingPackedBed: the packed
// bed of preset packed_bed_rising_gas below minimum fluidisation with collisions.sleep.
//
// Allocations are counted by interposing malloc (every operator new, and Eigen, end there);
// the counts are exact, the times medians of the machine's noise.

#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>

#include "sim/case/case_json.hpp"
#include "sim/case/presets.hpp"
#include "sim/simulation.hpp"

extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* pointer, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
}

namespace {
std::atomic<std::int64_t> g_allocations{0};
}  // namespace

extern "C" {
void* malloc(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(count, size);
}
void* realloc(void* pointer, std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(pointer, size);
}
int posix_memalign(void** pointer, std::size_t alignment, std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  *pointer = __libc_memalign(alignment, size);
  return *pointer == nullptr ? 12 : 0;  // ENOMEM
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_memalign(alignment, size);
}
}

namespace {

long minor_faults() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_minflt;
}

std::unique_ptr<riser::Simulation> simulation(const std::string& patch, int threads = 1,
                                              const char* preset = "inelastic") {
  const riser::CaseParseResult parsed =
      riser::parse_case(riser::merge_patch(riser::find_preset(preset)->json, patch));
  if (!parsed.ok()) return nullptr;
  return std::make_unique<riser::Simulation>(*parsed.value, threads);
}

// Times `steps` steps of `sim`, with their allocations, faults and stage times as counters.
void measure(benchmark::State& state, riser::Simulation& sim, int steps) {
  riser::StageTimes stages;
  std::int64_t allocations = 0;
  long faults = 0;
  double particle_steps = 0.0;
  for (auto _ : state) {
    for (int k = 0; k < steps; ++k) {
      particle_steps += static_cast<double>(sim.particles().size());
      const std::int64_t allocations_before = g_allocations.load();
      const long faults_before = minor_faults();
      const riser::StepReport report = sim.step();
      allocations += g_allocations.load() - allocations_before;
      faults += minor_faults() - faults_before;
      stages += report.times;
    }
  }
  const double total_steps = static_cast<double>(state.iterations()) * steps;
  state.counters["allocations_per_step"] = static_cast<double>(allocations) / total_steps;
  state.counters["page_faults_per_step"] = static_cast<double>(faults) / total_steps;
  state.counters["particles"] = particle_steps / total_steps;
  state.counters["forces_ns_per_particle"] = 1e9 * stages.forces_s / particle_steps;
  state.counters["collisions_ns_per_particle"] = 1e9 * stages.collisions_s / particle_steps;
  state.counters["sources_ns_per_particle"] = 1e9 * stages.sources_s / particle_steps;
  state.counters["gas_ms_per_step"] = 1e3 * stages.gas_s / total_steps;
  const double stage_s = stages.forces_s + stages.collisions_s + stages.sources_s + stages.gas_s;
  state.counters["ms_per_step"] = 1e3 * stage_s / total_steps;
}

// `sim` run to 0.1 s and then measured over 200 steps; a case this build refuses is reported as
// `refused`.
void measure_from_a_tenth_of_a_second(benchmark::State& state,
                                      const std::unique_ptr<riser::Simulation>& sim,
                                      const std::string& refused) {
  if (!sim) {
    state.SkipWithError(refused.c_str());
    return;
  }
  while (sim->time() < 0.1 - 1e-12)
    sim->step();
  measure(state, *sim, 200);
}

void BM_ReferenceRiserStep(benchmark::State& state) {
  static const char* const kAlgorithms[] = {"simple", "simplec", "piso"};
  const std::string algorithm = kAlgorithms[state.range(0)];
  auto sim = simulation(algorithm == "simple"
                            ? std::string("{}")
                            : R"({"gas": {"solver": {"algorithm": ")" + algorithm + R"("}}})",
                        static_cast<int>(state.range(1)));
  measure_from_a_tenth_of_a_second(state, sim,
                                   "this build has no gas.solver.algorithm " + algorithm);
}
BENCHMARK(BM_ReferenceRiserStep)
    ->ArgsProduct({{0, 1, 2}, {1}})
    ->Args({2, 2})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

// The reference case (SIMPLE) with coupling.undisturbed_gas_velocity, beside
// BM_ReferenceRiserStep/0: what the estimate of each particle's own disturbance costs.
void BM_ReferenceRiserStepUndisturbed(benchmark::State& state) {
  measure_from_a_tenth_of_a_second(
      state, simulation(R"({"coupling": {"undisturbed_gas_velocity": true}})"),
      "this build has no coupling.undisturbed_gas_velocity");
}
BENCHMARK(BM_ReferenceRiserStepUndisturbed)->Iterations(1)->Unit(benchmark::kSecond);

// The packed bed of preset packed_bed_rising_gas held below minimum fluidisation (0.12 m/s)
// with collisions.sleep, settled for 0.1 s: what a resting bed costs per particle, and that its
// steps allocate nothing once the resting contacts' work arrays have grown.
void BM_SleepingPackedBed(benchmark::State& state) {
  measure_from_a_tenth_of_a_second(state,
                                   simulation(R"({"collisions": {"sleep": {}},
      "boundaries": {"bottom": {"inflow_velocity_m_s": 0.12}}})",
                                              1, "packed_bed_rising_gas"),
                                   "this build has no collisions.sleep");
}
BENCHMARK(BM_SleepingPackedBed)->Iterations(1)->Unit(benchmark::kSecond);

void BM_ParticleStages(benchmark::State& state) {
  const std::int64_t n = state.range(0);
  const std::string diameter =
      riser::spec::format_number(0.0007 * std::sqrt(748.0 / static_cast<double>(n)));
  auto sim = simulation(R"({"feed": null,
      "species": [{"name": "sand", "diameter_m": )" +
                            diameter + R"(, "density_kg_m3": 2650}],
      "initial_particles": {"random_beds": [{"count": )" +
                            std::to_string(n) + R"(,
          "region": {"x_min_m": 0, "x_max_m": 0.07, "y_min_m": 0, "y_max_m": 0.03},
          "velocity_m_s": [0, 0], "velocity_disturbance_m_s": 0.05}]}})",
                        static_cast<int>(state.range(1)));
  if (!sim) {
    state.SkipWithError("the bed does not validate");
    return;
  }
  for (int k = 0; k < 5; ++k)
    sim->step();
  measure(state, *sim, 20);
}
BENCHMARK(BM_ParticleStages)
    ->ArgsProduct({{1000, 10000, 100000}, {1, 2}})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

}  // namespace
