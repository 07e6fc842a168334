// A bed of 2000 sand particles in rising gas (verify/packed_bed_rising_gas, on a coarser grid):
// fluidised, the time-averaged pressure drop across it equals its weight per area (slab one
// diameter deep, eq 21) within 3% - the momentum balance of a fluidised bed (Kunii and
// Levenspiel 1991, ch. 3); below minimum fluidisation the gas does not lift it and carries only
// part of its weight. The pressure drop is taken between the lowest and the highest row of
// pressure nodes (the gas momentum equations span exactly that), less the gas's own weight.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "sim/simulation.hpp"
#include "tests/support/scene.hpp"

namespace riser {
namespace {

double bed_pressure_drop(const Simulation& sim) {
  const GasPhase& gas = sim.gas();
  const StaggeredGrid& grid = gas.grid();
  const auto row_mean = [&](std::int32_t j) {
    double sum = 0.0;
    for (std::int32_t i = 0; i < grid.nx(); ++i)
      sum += gas.state().p[grid.cell(i, j)];
    return sum / grid.nx();
  };
  const double span = sim.spec().domain.height_m - grid.dy();
  const double gas_weight =
      sim.spec().gas->density_kg_m3 * std::fabs(sim.spec().gravity_m_s2.y) * span;
  return row_mean(0) - row_mean(grid.ny() - 1) - gas_weight;
}

double bed_weight_per_area(const Simulation& sim) {
  const ParticleStore& p = sim.particles().particles();
  double weight = 0.0;
  double diameter = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    weight += p.mass_of(i) * std::fabs(sim.spec().gravity_m_s2.y);
    diameter += 2.0 * p.radius[i];
  }
  const double depth = diameter / static_cast<double>(p.size());
  return weight / (sim.spec().domain.width_m * depth);
}

// At 1 m/s the preset's 2000 particles are carried by the gas within 0.2 s; a coarser grid than
// the preset's keeps the test short.
constexpr const char* kCoarseBed =
    R"({"gas": {"grid": {"nx": 8, "ny": 24}}, "time": {"end_s": 0.4}})";

TEST(FluidizedBed, PressureDropEqualsBedWeight) {
  Simulation sim(test::preset_case("packed_bed_rising_gas", kCoarseBed));
  double sum = 0.0;
  int samples = 0;
  while (!sim.finished()) {
    sim.step();
    if (sim.time() > 0.2) {
      sum += bed_pressure_drop(sim);
      ++samples;
    }
  }
  const double mean = sum / samples;
  const double weight = bed_weight_per_area(sim);
  EXPECT_NEAR(mean / weight, 1.0, 0.03) << mean << " Pa against " << weight << " Pa";
  RecordProperty("pressure_drop_over_weight", std::to_string(mean / weight));
}

double highest_particle(const Simulation& sim) {
  double top = 0.0;
  for (const Vec2 r : sim.particles().particles().position)
    top = std::max(top, r.y);
  return top;
}

// 600 particles (a bed 4 mm deep) at 0.05 m/s: far below what carries them in this model.
TEST(FluidizedBed, BelowMinimumFluidizationTheBedStaysDown) {
  Simulation sim(test::preset_case("packed_bed_rising_gas", R"({
      "gas": {"grid": {"nx": 8, "ny": 24}, "initial_velocity_m_s": [0, 0.05]},
      "boundaries": {"bottom": {"inflow_velocity_m_s": 0.05}}, "time": {"end_s": 0.3},
      "initial_particles": {"random_beds": [{"count": 600,
          "region": {"x_min_m": 0, "x_max_m": 0.07, "y_min_m": 0, "y_max_m": 0.02}}]}})"));
  const double initial_top = highest_particle(sim);
  double largest_drop = 0.0;
  while (!sim.finished()) {
    sim.step();
    EXPECT_LE(highest_particle(sim), initial_top + 1e-3) << "at t = " << sim.time();
    if (sim.time() > 0.15) largest_drop = std::max(largest_drop, bed_pressure_drop(sim));
  }
  // The loose initial bed settles instead of rising, and the gas carries only part of it.
  EXPECT_LT(highest_particle(sim), 0.6 * initial_top);
  EXPECT_LT(largest_drop, 0.5 * bed_weight_per_area(sim));
}

}  // namespace
}  // namespace riser
