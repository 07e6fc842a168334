// Self-induced slip (docs/coupling.md, Known limits): a particle two-way coupled to the gas
// spreads its drag back onto the faces it reads its gas velocity from (paper eqs 20-21), so it
// slows the gas it sees. Measured on the paper's grid (22 x 44 cells over 7 cm x 37.8 cm, the
// gas of Table 1, PISO at 5e-5 s): one particle hovers in gas rising at its terminal velocity
// (Schiller-Naumann, 6.09 m/s for the 0.7 mm sand, 6.80 m/s for the 1.2 mm alumina; the frame in
// which settling in still gas is steady), once one-way and once two-way. The difference of the
// gas velocities it reads, over the terminal velocity, is the deficit of its slip against an
// isolated particle's. By Newton's third law it is positive; the bound (stated below, about 1.5
// times the measured value) keeps the known deficit from growing unseen.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sim/accuracy/references.hpp"
#include "sim/simulation.hpp"
#include "tests/support/scene.hpp"

namespace riser {
namespace {

struct Grain {
  const char* name;
  double diameter_m;
  double density_kg_m3;
};

// The reference case's riser, gas and solver with one particle and no feed.
Case hover_case(const Grain& grain, double inflow_m_s, const char* mode) {
  const std::string u = std::to_string(inflow_m_s);
  const std::string name = grain.name;
  return test::preset_case("inelastic", R"({"feed": null,
    "boundaries": {"bottom": {"inflow_velocity_m_s": )" +
                                            u + R"(}},
    "gas": {"initial_velocity_m_s": [0, )" + u +
                                            R"(]},
    "species": [{"name": ")" + name + R"(", "diameter_m": )" +
                                            std::to_string(grain.diameter_m) +
                                            R"(, "density_kg_m3": )" +
                                            std::to_string(grain.density_kg_m3) + R"(}],
    "coupling": {"mode": ")" + std::string(mode) +
                                            R"("},
    "initial_particles": {"random_beds": null,
      "particles": [{"position_m": [0.035, 0.1], "species": ")" +
                                            name + R"("}]},
    "time": {"end_s": 0.02}})");
}

// The vertical gas velocity the particle reads, averaged over the last 5 ms of 20 ms (the
// disturbance settles within a few milliseconds: a cell is crossed in 0.5 ms).
double gas_velocity_seen(const Case& c) {
  Simulation sim(c);
  double sum = 0.0;
  int samples = 0;
  while (!sim.finished()) {
    sim.step();
    if (sim.time() > 0.015) {
      sum += sim.drag_ledger().gas_velocity.at(0).y;
      ++samples;
    }
  }
  return sum / samples;
}

double deficit(const Grain& grain) {
  const double terminal =
      terminal_velocity({grain.diameter_m, grain.density_kg_m3, 4.7, 9.81, {0.32, 4.552e-5}});
  const double one_way = gas_velocity_seen(hover_case(grain, terminal, "one_way"));
  const double two_way = gas_velocity_seen(hover_case(grain, terminal, "two_way"));
  // One-way, the particle reads the stream's core (faster than the mean by the wall layers).
  EXPECT_NEAR(one_way / terminal, 1.0, 0.05) << grain.name;
  return (one_way - two_way) / terminal;
}

TEST(SelfInducedSlip, SandSlowsItsOwnGasByAFewPercentOfItsTerminalVelocity) {
  const double d = deficit({"sand", 0.7e-3, 2650.0});
  EXPECT_GT(d, 0.0);
  EXPECT_LT(d, 0.08);  // measured 0.054
  RecordProperty("slip_deficit", std::to_string(d));
}

TEST(SelfInducedSlip, AluminaSlowsItsOwnGasMore) {
  const double d = deficit({"alumina", 1.2e-3, 1350.0});
  EXPECT_GT(d, 0.0);
  EXPECT_LT(d, 0.10);  // measured 0.064
  RecordProperty("slip_deficit", std::to_string(d));
}

}  // namespace
}  // namespace riser
