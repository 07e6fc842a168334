// The coupled time step (sim/simulation.cpp): Newton's third law between particles and gas at
// every step (paper eq 20; docs/design.md section 2.5), particle number balance, a checkpoint that
// continues bit for bit, and scenes that pay only for the physics they have.

#include "sim/simulation.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <memory>

#include "sim/case/case_steering.hpp"
#include "tests/support/scene.hpp"

namespace riser {
namespace {

// The reference case, shortened.
Case short_reference_case() {
  return test::preset_case("inelastic", R"({"time": {"end_s": 0.01}})");
}

TEST(Simulation, DragImpulsesCancelAtEveryStep) {
  Simulation sim(short_reference_case());
  double largest = 0.0;
  for (int k = 0; k < 80; ++k) {
    const StepReport report = sim.step();
    ASSERT_TRUE(report.gas.has_value());
    EXPECT_GT(norm(report.exchange.particle_impulse), 0.0);
    largest = std::max(largest, report.exchange.relative_imbalance);
  }
  // Round-off of sums over about 800 particles.
  EXPECT_LT(largest, 1e-12);
  RecordProperty("largest_relative_imbalance", testing::PrintToString(largest));
}

TEST(Simulation, ParticleNumberBalances) {
  // Initial particles near the top rise fast and leave while the feed brings new ones in.
  Simulation sim(test::preset_case("inelastic", R"({"time": {"end_s": 0.004},
      "feed": {"particles_per_s": 40000},
      "initial_particles": {"random_beds": [{"count": 100, "velocity_m_s": [0, 6],
          "region": {"x_min_m": 0, "x_max_m": 0.07, "y_min_m": 0.33, "y_max_m": 0.37}}]}})"));
  const auto initial = static_cast<std::int64_t>(sim.particles().size());
  while (!sim.finished())
    sim.step();
  const ParticleTally& tally = sim.tally();
  EXPECT_GT(tally.fed[0], 100);
  EXPECT_GT(tally.left[0][0] + tally.left[0][1], 0);
  EXPECT_EQ(static_cast<std::int64_t>(sim.particles().size()),
            initial + tally.fed[0] - tally.left[0][0] - tally.left[0][1]);
  EXPECT_EQ(sim.steps(), 80);
}

template <typename T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

TEST(Simulation, CheckpointContinuesBitForBit) {
  const Case c = short_reference_case();
  Simulation straight(c);
  for (int k = 0; k < 30; ++k)
    straight.step();
  BinaryWriter image;
  straight.save(image);
  for (int k = 0; k < 30; ++k)
    straight.step();

  Simulation resumed(c);
  BinaryReader reader(image.bytes());
  resumed.restore(reader);
  EXPECT_TRUE(reader.at_end());
  EXPECT_EQ(resumed.steps(), 30);
  for (int k = 0; k < 30; ++k)
    resumed.step();
  const ParticleStore& a = straight.particles();
  const ParticleStore& b = resumed.particles();
  EXPECT_TRUE(same_bits(a.position, b.position));
  EXPECT_TRUE(same_bits(a.velocity, b.velocity));
  EXPECT_TRUE(same_bits(a.spin, b.spin));
  EXPECT_TRUE(same_bits(a.id, b.id));
  EXPECT_TRUE(same_bits(a.last_collision_time, b.last_collision_time));
  EXPECT_TRUE(same_bits(straight.gas().state().u.values(), resumed.gas().state().u.values()));
  EXPECT_TRUE(same_bits(straight.gas().state().v.values(), resumed.gas().state().v.values()));
  EXPECT_TRUE(same_bits(straight.gas().state().p.values(), resumed.gas().state().p.values()));
  EXPECT_TRUE(same_bits(straight.porosity().values(), resumed.porosity().values()));
  EXPECT_EQ(straight.tally().fed, resumed.tally().fed);
}

// The superficial volume inflow through the bottom side, per metre of depth: the sum over its
// faces of eps v dx (m^2/s).
double bottom_inflow(const Simulation& sim) {
  const StaggeredGrid& grid = sim.gas().grid();
  const GasState& gas = sim.gas().state();
  double inflow = 0.0;
  for (std::int32_t i = 0; i < grid.nx(); ++i)
    inflow += gas.eps[grid.cell(i, 0)] * gas.v[grid.south(i, 0)] * grid.dx();
  return inflow;
}

TEST(Simulation, ASteeredInletCarriesItsNewInflowFromTheNextStep) {
  // The paper's inlet, 6.5 m/s into a riser 0.07 m wide, turned up to 8 m/s after 20 steps: the
  // next step's bottom faces carry 8 m/s x 0.07 m of superficial flux (eq 17's boundary
  // condition), to round-off.
  const Case c = short_reference_case();
  Simulation sim(c);
  for (int k = 0; k < 20; ++k)
    sim.step();
  EXPECT_NEAR(bottom_inflow(sim), 6.5 * 0.07, 1e-12);
  const Case steered = test::preset_case("inelastic", R"({"time": {"end_s": 0.01},
                                         "boundaries": {"bottom": {"inflow_velocity_m_s": 8.0}}})");
  ASSERT_TRUE(unsteerable_changes(write_case_json(c), write_case_json(steered)).empty());
  sim.steer(steered);
  EXPECT_EQ(sim.spec().boundaries.bottom.inflow_velocity_m_s, 8.0);
  sim.step();
  EXPECT_NEAR(bottom_inflow(sim), 8.0 * 0.07, 1e-12);
}

TEST(Simulation, ASteeredFeedKeepsWhatWasDueAndFeedsAtItsNewRateFromThen) {
  // 5500 particles a second for 100 steps of 5e-5 s (27.5 due), then 20 000 a second for 100
  // more (100 more due): 127 fed in all, the fraction carried over the change.
  const Case c = test::preset_case("inelastic", R"({"time": {"end_s": 0.02}})");
  Simulation sim(c);
  for (int k = 0; k < 100; ++k)
    sim.step();
  EXPECT_EQ(sim.tally().fed.at(0), 27);
  sim.steer(test::preset_case("inelastic", R"({"time": {"end_s": 0.02},
                                                "feed": {"particles_per_s": 20000}})"));
  for (int k = 0; k < 100; ++k)
    sim.step();
  EXPECT_EQ(sim.tally().fed.at(0), 127);
}

TEST(Simulation, SteeringTheEndTimeMovesTheEnd) {
  Simulation sim(short_reference_case());
  EXPECT_EQ(sim.total_steps(), 200);
  sim.steer(test::preset_case("inelastic", R"({"time": {"end_s": 0.002}})"));
  EXPECT_EQ(sim.total_steps(), 40);
  for (int k = 0; k < 40; ++k)
    sim.step();
  EXPECT_TRUE(sim.finished());
}

TEST(Simulation, ASteeredRunResumesFromItsCheckpointBitForBit) {
  // The feed's count due is in the checkpoint, so a steered feed continues exactly.
  const Case c = short_reference_case();
  const Case steered = test::preset_case(
      "inelastic", R"({"time": {"end_s": 0.01}, "feed": {"particles_per_s": 12345}})");
  Simulation straight(c);
  for (int k = 0; k < 25; ++k)
    straight.step();
  straight.steer(steered);
  for (int k = 0; k < 10; ++k)
    straight.step();
  BinaryWriter image;
  straight.save(image);
  for (int k = 0; k < 25; ++k)
    straight.step();
  Simulation resumed(steered);
  BinaryReader reader(image.bytes());
  resumed.restore(reader);
  for (int k = 0; k < 25; ++k)
    resumed.step();
  EXPECT_TRUE(same_bits(straight.particles().position, resumed.particles().position));
  EXPECT_EQ(straight.tally().fed, resumed.tally().fed);
}

TEST(Simulation, ResultsAreBitForBitTheSameOnOneTwoAndThreeThreads) {
  // The reference case with a bed of 3000 (so that every parallel loop has work for a team), 200
  // steps: every particle array, the gas fields, the porosity, the pressure solver's factor
  // count and the reports of every step, bit for bit. (Not the checkpoint image as bytes: the
  // collision sequence's predicted events carry padding, whose bytes are unspecified.)
  const Case c = test::preset_case("inelastic", R"({"time": {"end_s": 0.01},
      "initial_particles": {"random_beds": [{"count": 3000,
          "region": {"x_min_m": 0, "x_max_m": 0.07, "y_min_m": 0, "y_max_m": 0.1}}]}})");
  struct Outcome {
    std::unique_ptr<Simulation> sim;
    std::vector<double> reported;
  };
  const auto run = [&c](int threads) {
    Outcome outcome{std::make_unique<Simulation>(c, threads), {}};
    for (int k = 0; k < 200; ++k) {
      const StepReport report = outcome.sim->step();
      outcome.reported.push_back(report.gas->mass_residual);
      outcome.reported.push_back(report.gas->momentum_residual);
      outcome.reported.push_back(report.exchange.particle_impulse.y);
      outcome.reported.push_back(static_cast<double>(report.sequence.pair_collisions));
    }
    return outcome;
  };
  const Outcome one = run(1);
  for (const int threads : {2, 3}) {
    const Outcome other = run(threads);
    const ParticleStore& a = one.sim->particles();
    const ParticleStore& b = other.sim->particles();
    EXPECT_TRUE(same_bits(a.position, b.position)) << threads << " threads";
    EXPECT_TRUE(same_bits(a.velocity, b.velocity)) << threads << " threads";
    EXPECT_TRUE(same_bits(a.spin, b.spin)) << threads << " threads";
    EXPECT_TRUE(same_bits(a.id, b.id)) << threads << " threads";
    EXPECT_TRUE(same_bits(a.last_collision_time, b.last_collision_time)) << threads << " threads";
    const GasState& gas_a = one.sim->gas().state();
    const GasState& gas_b = other.sim->gas().state();
    EXPECT_TRUE(same_bits(gas_a.u.values(), gas_b.u.values())) << threads << " threads";
    EXPECT_TRUE(same_bits(gas_a.v.values(), gas_b.v.values())) << threads << " threads";
    EXPECT_TRUE(same_bits(gas_a.p.values(), gas_b.p.values())) << threads << " threads";
    EXPECT_TRUE(same_bits(one.sim->porosity().values(), other.sim->porosity().values()));
    EXPECT_TRUE(same_bits(other.reported, one.reported)) << threads << " threads";
    EXPECT_EQ(one.sim->tally().fed, other.sim->tally().fed);
  }
}

TEST(Simulation, SceneWithoutGasHasNoGasStages) {
  Simulation sim(test::preset_case("granular_gas_cooling", R"({"time": {"end_s": 0.001}})"));
  EXPECT_FALSE(sim.has_gas());
  const StepReport report = sim.step();
  EXPECT_FALSE(report.gas.has_value());
  EXPECT_EQ(report.times.sources_s, 0.0);
  EXPECT_EQ(report.times.gas_s, 0.0);
}

TEST(Simulation, OneWayGasDoesNotSeeTheParticles) {
  Simulation sim(test::preset_case("settling_sand", R"({"time": {"end_s": 0.01}})"));
  for (int k = 0; k < 20; ++k)
    sim.step();
  for (const double eps : sim.gas().state().eps.values())
    EXPECT_EQ(eps, 1.0);
  for (const double v : sim.gas().state().v.values())
    EXPECT_NEAR(v, 0.0, 1e-12);
  // The particle is falling, slowed by drag: below free fall after 20 steps of 5e-5 s.
  const double vy = sim.particles().velocity[0].y;
  EXPECT_LT(vy, 0.0);
  EXPECT_GT(vy, -9.81 * 20 * 5e-5);
}

}  // namespace
}  // namespace riser
