// The event-driven collision sequence (sim/step/collision_sequence.cpp), through Simulation:
// exact two-body results, invariants of many-body runs, walls, periodic sides, outflow, the
// runaway guard, and agreement between the cell search and an all-pairs search.

#include "sim/step/collision_sequence.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "sim/core/simulation_error.hpp"
#include "tests/support/scene.hpp"

namespace riser {
namespace {

using test::count_overlaps;
using test::kinetic_energy;
using test::momentum;

// Positions and velocities of two runs of the same particles agree within `tolerance`.
void expect_same_motion(const ParticleStore& a, const ParticleStore& b, double tolerance) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_NEAR(a.position[i].x, b.position[i].x, tolerance) << i;
    ASSERT_NEAR(a.position[i].y, b.position[i].y, tolerance) << i;
    ASSERT_NEAR(a.velocity[i].x, b.velocity[i].x, tolerance) << i;
    ASSERT_NEAR(a.velocity[i].y, b.velocity[i].y, tolerance) << i;
  }
}

// A closed 0.1 m box without gas or gravity holding the given particles (JSON list).
Case box_case(const std::string& particles, const std::string& extra = "") {
  const std::string text = R"({"domain": {"width_m": 0.1, "height_m": 0.1}, "gas": null,
    "gravity_m_s2": [0, 0],
    "species": [{"name": "bead", "diameter_m": 1e-3, "density_kg_m3": 2500}],
    "time": {"dt_s": 1e-3, "end_s": 1}, "output": {"snapshot_interval_s": 0.01},
    "initial_particles": {"particles": )" +
                           particles + "}" + extra + "}";
  return test::parsed_case(text);
}

TEST(CollisionSequence, HeadOnPairCollidesAtTheRightTimeAndPlace) {
  // Beads 1 mm wide, centres 10 mm apart, closing at 2 m/s: contact after 4.5 ms, then with
  // e = 0.5 and equal masses they separate at 1 m/s. After 10 ms each has moved 4.5 mm in and
  // then 0.5 m/s x 5.5 ms = 2.75 mm back.
  Simulation scene(box_case(R"([
      {"position_m": [0.045, 0.05], "velocity_m_s": [1, 0], "species": "bead"},
      {"position_m": [0.055, 0.05], "velocity_m_s": [-1, 0], "species": "bead"}])",
                            R"(, "collisions": {"particle_particle": {"restitution": 0.5},
                                     "collapse_remedy": {"kind": "none"}})"));
  for (int k = 0; k < 10; ++k)
    scene.step();
  const ParticleStore& s = scene.particles();
  EXPECT_NEAR(s.velocity[0].x, -0.5, 1e-12);
  EXPECT_NEAR(s.velocity[1].x, 0.5, 1e-12);
  EXPECT_NEAR(s.position[0].x, 0.0495 - 0.00275, 1e-12);
  EXPECT_NEAR(s.position[1].x, 0.0505 + 0.00275, 1e-12);
  EXPECT_EQ(scene.tally().pair_collisions, 1);
}

TEST(CollisionSequence, TheCollapseRemedyCountsTheCollisionsItMadeElastic) {
  // The head-on pair above, closing at 2 m/s with e = 0.5: under a restitution threshold of
  // 3 m/s the collision is elastic (they part at 1 m/s each, the energy kept) and counted;
  // under 1 m/s it keeps e and is not.
  for (const double threshold : {3.0, 1.0}) {
    Simulation scene(box_case(R"([
        {"position_m": [0.045, 0.05], "velocity_m_s": [1, 0], "species": "bead"},
        {"position_m": [0.055, 0.05], "velocity_m_s": [-1, 0], "species": "bead"}])",
                              R"(, "collisions": {"particle_particle": {"restitution": 0.5},
                "collapse_remedy": {"kind": "restitution_threshold", "normal_velocity_m_s": )" +
                                  std::to_string(threshold) + "}}"));
    std::int64_t remedied = 0;
    for (int k = 0; k < 10; ++k)
      remedied += scene.step().sequence.remedy_collisions;
    const bool elastic = threshold > 2.0;
    EXPECT_EQ(remedied, elastic ? 1 : 0) << threshold;
    EXPECT_NEAR(scene.particles().velocity[0].x, elastic ? -1.0 : -0.5, 1e-12) << threshold;
    EXPECT_EQ(scene.tally().pair_collisions, 1);
  }
}

TEST(CollisionSequence, WithoutCollisionsParticlesPassThroughButWallsStillReflect) {
  Simulation scene(box_case(R"([
      {"position_m": [0.045, 0.05], "velocity_m_s": [1, 0], "species": "bead"},
      {"position_m": [0.055, 0.05], "velocity_m_s": [-1, 0], "species": "bead"}])",
                            R"(, "collisions": {"enabled": false,
                                     "particle_wall": {"restitution": 1.0}})"));
  for (int k = 0; k < 10; ++k)
    scene.step();
  EXPECT_NEAR(scene.particles().position[0].x, 0.055, 1e-12);  // passed straight through
  for (int k = 0; k < 50; ++k)
    scene.step();  // 60 ms: reaches a wall
  EXPECT_EQ(scene.tally().pair_collisions, 0);
  EXPECT_EQ(scene.tally().wall_collisions, 2);
  EXPECT_NEAR(scene.particles().velocity[0].x, -1.0, 1e-12);
}

// A dense random elastic gas in a periodic box: momentum and energy conserved to round-off,
// never an overlap.
TEST(CollisionSequence, ElasticPeriodicGasConservesMomentumAndEnergy) {
  Case c = test::preset_case("granular_gas_cooling", R"({
      "collisions": {"particle_particle": {"restitution": 1.0}, "collapse_remedy": {"kind": "none"}},
      "initial_particles": {"random_beds": [{"count": 2000,
          "region": {"x_min_m": 0, "x_max_m": 0.1, "y_min_m": 0, "y_max_m": 0.1},
          "velocity_m_s": [0.3, -0.2], "velocity_disturbance_m_s": 1.0}]}})");
  Simulation scene(c);
  const Vec2 p0 = momentum(scene.particles());
  const double e0 = kinetic_energy(scene.particles());
  for (int k = 0; k < 40; ++k) {
    scene.step();
    ASSERT_EQ(count_overlaps(scene), 0U) << "step " << k;
  }
  const Vec2 p1 = momentum(scene.particles());
  EXPECT_GT(scene.tally().pair_collisions, 10000);
  const double scale = 2000 * scene.particles().mass_of(0) * 1.0;
  EXPECT_NEAR(p1.x, p0.x, 1e-12 * scale);
  EXPECT_NEAR(p1.y, p0.y, 1e-12 * scale);
  EXPECT_NEAR(kinetic_energy(scene.particles()), e0, 1e-11 * e0);
  for (const Vec2 p : scene.particles().position) {
    ASSERT_GE(p.x, 0.0);
    ASSERT_LT(p.x, 0.1);
    ASSERT_GE(p.y, 0.0);
    ASSERT_LT(p.y, 0.1);
  }
}

// The cell search must find exactly the collisions an all-pairs search finds.
TEST(CollisionSequence, CellSearchAgreesWithAllPairs) {
  const std::string patch = R"({"collisions": {"particle_particle": {"restitution": 0.9,
      "friction": 0.3}, "search_cell_diameters": %s},
      "initial_particles": {"random_beds": [{"count": 300,
          "region": {"x_min_m": 0, "x_max_m": 0.1, "y_min_m": 0, "y_max_m": 0.1},
          "velocity_disturbance_m_s": 1.0}]}})";
  const auto with_cells = [&patch](const char* cells) {
    std::string text = patch;
    text.replace(text.find("%s"), 2, cells);
    return test::preset_case("granular_gas_cooling", text);
  };
  Simulation cells(with_cells("1"));
  Simulation all_pairs(with_cells("1e9"));
  // Hard-sphere dynamics amplify round-off at every collision (the searches sync particles at
  // different events), so the comparison is over the first 10 steps, within 1e-10.
  for (int k = 0; k < 10; ++k) {
    cells.step();
    all_pairs.step();
  }
  EXPECT_GT(cells.tally().pair_collisions, 100);
  EXPECT_EQ(cells.tally().pair_collisions, all_pairs.tally().pair_collisions);
  const ParticleStore& a = cells.particles();
  const ParticleStore& b = all_pairs.particles();
  expect_same_motion(a, b, 1e-10);
  for (std::size_t i = 0; i < a.size(); ++i)
    ASSERT_NEAR(a.spin[i], b.spin[i], 1e-6) << i;  // rad/s; R w ~ 1e-10 m/s
}

// Without forces a step boundary changes no particle's motion, so the sequence keeps its
// predictions from step to step. Event-driven dynamics do not depend on where the steps fall:
// ten steps of 1 ms must give what one step of 10 ms gives (one prediction of every particle),
// to round-off (hard-sphere dynamics amplify it at each collision, so within 1e-10 m).
TEST(CollisionSequence, KeptPredictionsGiveWhatOneLongStepGives) {
  const std::string patch = R"({"collisions": {"particle_particle": {"restitution": 0.9}},
      "initial_particles": {"random_beds": [{"count": 400,
          "region": {"x_min_m": 0, "x_max_m": 0.1, "y_min_m": 0, "y_max_m": 0.1},
          "velocity_disturbance_m_s": 1.0}]}, "time": {"dt_s": %s}})";
  const auto with_dt = [&patch](const char* dt) {
    std::string text = patch;
    text.replace(text.find("%s"), 2, dt);
    return test::preset_case("granular_gas_cooling", text);
  };
  Simulation short_steps(with_dt("0.001"));
  Simulation long_step(with_dt("0.01"));
  for (int k = 0; k < 10; ++k)
    short_steps.step();
  long_step.step();
  EXPECT_GT(long_step.tally().pair_collisions, 100);
  EXPECT_EQ(short_steps.tally().pair_collisions, long_step.tally().pair_collisions);
  EXPECT_EQ(short_steps.tally().wall_collisions, long_step.tally().wall_collisions);
  expect_same_motion(short_steps.particles(), long_step.particles(), 1e-10);
}

// A checkpoint holds the kept predictions, so a resumed run makes the same choices, bit for bit,
// as one that went on.
TEST(CollisionSequence, ResumedRunWithKeptPredictionsContinuesBitForBit) {
  const Case c = test::preset_case("granular_gas_cooling");
  Simulation through(c);
  for (int k = 0; k < 5; ++k)
    through.step();
  BinaryWriter out;
  through.save(out);
  Simulation resumed(c);
  BinaryReader in(out.bytes());
  resumed.restore(in);
  for (int k = 0; k < 5; ++k) {
    through.step();
    resumed.step();
  }
  EXPECT_GT(through.tally().pair_collisions, 0);
  EXPECT_EQ(through.tally().pair_collisions, resumed.tally().pair_collisions);
  expect_same_motion(through.particles(), resumed.particles(), 0.0);  // bit for bit
}

TEST(CollisionSequence, OutletRemovesAndCountsBySpeciesAndOrigin) {
  Case c =
      box_case(R"([
      {"position_m": [0.05, 0.09], "velocity_m_s": [0, 2], "species": "bead"},
      {"position_m": [0.02, 0.05], "velocity_m_s": [0, -1], "species": "bead"}])",
               R"(, "boundaries": {"top": {"kind": "outlet"}}, "feed": {"particles_per_s": 1000,
                        "velocity_m_s": [0, 5]}, "collisions": {"enabled": false})");
  Simulation scene(c);
  for (int k = 0; k < 100; ++k)
    scene.step();
  // The initial particle at y = 0.09 leaves after 5 ms; the other falls, bounces and stays.
  EXPECT_EQ(scene.tally().left[0][0], 1);
  // Fed ones rise 0.1 m at 5 m/s in 20 ms: about 100 fed over 0.1 s, about 80 of them left.
  EXPECT_EQ(scene.tally().fed[0], 100);
  EXPECT_NEAR(static_cast<double>(scene.tally().left[0][1]), 80.0, 2.0);
  EXPECT_EQ(static_cast<std::int64_t>(scene.particles().size()),
            2 + scene.tally().fed[0] - scene.tally().left[0][0] - scene.tally().left[0][1]);
}

TEST(CollisionSequence, RunawayGuardNamesTheParticleAndTheTime) {
  // A plastic (e = 0) column on the floor without a remedy collapses inelastically.
  Case c = test::preset_case("bouncing_column", R"({
      "collisions": {"particle_particle": {"restitution": 0.0}, "particle_wall": {"restitution": 0.0},
                     "collapse_remedy": {"kind": "none"}, "max_collisions_per_particle_per_step": 1000}})");
  Simulation scene(c);
  try {
    for (int k = 0; k < 20000; ++k)
      scene.step();
    FAIL() << "the collapse was not caught";
  } catch (const SimulationError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("runaway collision sequence at t = "), std::string::npos) << message;
    // The bottom bead (id 0) is the one caught between the floor and the column.
    EXPECT_NE(message.find("particle 0 (species bead, at (0.01, "), std::string::npos) << message;
    EXPECT_GT(std::stod(message.substr(message.find("t = ") + 4)), 0.0) << message;
    EXPECT_NE(message.find("collapse_remedy"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace riser
