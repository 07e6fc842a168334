// The resting contacts of collisions.sleep (sim/step/resting_contacts.cpp): each hook on its
// own, on beads placed by hand, then the model inside the collision sequence. A sleeper is a
// partner of infinite mass at rest (the paper's wall, section 2.1), held while its supports lie
// within the 60-degree support cone (docs/design.md section 2.3); the expected heights, speeds
// and counts follow from the geometry of touching beads and from free fall, to round-off or to
// the stated margin.

#include "sim/step/resting_contacts.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "sim/particles/neighbour_grid.hpp"
#include "sim/particles/particle_model.hpp"
#include "tests/support/scene.hpp"

namespace riser {
namespace {

using test::count_overlaps;

constexpr double kRadius = 5e-4;  // the bead of the cases below, 1 mm across

// A closed 0.1 m box under gravity with sleeping particles (collisions.sleep, speed 0.01 m/s),
// smooth plastic contacts unless `contacts` says otherwise, and the given wake speed.
Case sleeping_box_case(const std::string& particles, double wake_speed_m_s,
                       const std::string& contacts = R"("particle_particle": {"restitution": 0.0,
                           "friction": 0.0}, "particle_wall": {"restitution": 0.0, "friction": 0.0})") {
  const std::string text = R"({"domain": {"width_m": 0.1, "height_m": 0.1}, "gas": null,
    "gravity_m_s2": [0, -9.81],
    "species": [{"name": "bead", "diameter_m": 1e-3, "density_kg_m3": 2500}],
    "time": {"dt_s": 1e-3, "end_s": 1}, "output": {"snapshot_interval_s": 0.01},
    "collisions": {)" + contacts +
                           R"(, "sleep": {"speed_m_s": 0.01, "wake_speed_m_s": )" +
                           std::to_string(wake_speed_m_s) + R"(}},
    "initial_particles": {"particles": )" +
                           particles + "}}";
  return test::parsed_case(text);
}

// The hooks on beads placed by hand: the model of a sleeping box, its search grid holding the
// beads, and the resting contacts over them.
struct HandPlacedBeads {
  explicit HandPlacedBeads(const std::vector<Vec2>& positions)
      : model(sleeping_box_case("[]", 0.05)),
        grid(model.box(), 2.0 * kRadius),
        geometry(model, grid),
        contacts(geometry) {
    for (const Vec2 p : positions)
      store.add({.position = p, .radius = kRadius, .density = 2500.0});
    grid.clear(store.size());
    for (std::size_t i = 0; i < store.size(); ++i)
      grid.insert(i, grid.cell_at(store.position[i]));
  }
  ParticleModel model;
  NeighbourGrid grid;
  ContactGeometry geometry;
  RestingContacts contacts;
  ParticleStore store;
};

// A column of two touching beads on the floor: A at rest on it, B on A.
const std::vector<Vec2> kColumnOfTwo = {{0.05, kRadius}, {0.05, 3.0 * kRadius}};
const Vec2 kUp{0.0, 1.0};

TEST(RestingContacts, ASleeperHoldsOnlyAKickThatLeansIntoItsSupportsWithinTheCone) {
  HandPlacedBeads beads(kColumnOfTwo);
  ParticleStore& s = beads.store;
  s.asleep[0] = 1;
  EXPECT_TRUE(RestingContacts::holds(s, 0, {0.0, -1e-3}, kUp)) << "straight down";
  EXPECT_TRUE(RestingContacts::holds(s, 0, {1e-3, -1e-3}, kUp)) << "45 degrees from down";
  EXPECT_FALSE(RestingContacts::holds(s, 0, {2e-3, -1e-3}, kUp)) << "63 degrees: outside 60";
  EXPECT_FALSE(RestingContacts::holds(s, 0, {0.0, 1e-3}, kUp)) << "upwards";
  EXPECT_FALSE(RestingContacts::holds(s, 1, {0.0, -1e-3}, kUp)) << "an awake bead is not held";
}

TEST(RestingContacts, AtTheStartOfAStepASleeperOnAnAwakeBeadWakesAndOneOnTheFloorSleepsOn) {
  HandPlacedBeads beads(kColumnOfTwo);
  ParticleStore& s = beads.store;
  s.asleep[1] = 1;  // B asleep on A, which is awake: not a support
  beads.contacts.begin_step(s, 1e-3);
  EXPECT_EQ(s.asleep[1], 0);
  s.asleep[0] = 1;  // A asleep on the floor, B asleep on A: both held
  s.asleep[1] = 1;
  beads.contacts.begin_step(s, 1e-3);
  EXPECT_EQ(s.asleep[0], 1);
  EXPECT_EQ(s.asleep[1], 1);
}

TEST(RestingContacts, AnImpactAboveTheWakeSpeedWakesTheSleeperAndWhatItSupports) {
  HandPlacedBeads beads({{0.05, kRadius}, {0.05, 3.0 * kRadius}, {0.05 + 2.0 * kRadius, kRadius}});
  ParticleStore& s = beads.store;
  s.asleep[0] = 1;
  s.asleep[1] = 1;
  beads.contacts.begin_step(s, 1e-3);
  // C comes at A from the right along the floor; the normal from A to C is +x.
  s.velocity[2] = {-0.03, 0.0};
  EXPECT_TRUE(beads.contacts.sleeper_holds(s, 2, 0, {1.0, 0.0})) << "0.03 m/s < 0.05 m/s";
  EXPECT_EQ(s.asleep[0], 1);
  s.velocity[2] = {-0.2, 0.0};
  EXPECT_FALSE(beads.contacts.sleeper_holds(s, 2, 0, {1.0, 0.0}));
  EXPECT_EQ(s.asleep[0], 0);
  EXPECT_EQ(s.asleep[1], 0) << "B lay on A: it wakes with it";
}

TEST(RestingContacts, ASlowBeadStopsAfterACollisionAndSleepsOnlyOnASupport) {
  HandPlacedBeads beads({{0.05, kRadius}, {0.02, kRadius}});
  ParticleStore& s = beads.store;
  beads.contacts.begin_step(s, 1e-3);
  const Vec2 floor_normal = kUp;
  s.velocity[0] = {0.004, 0.0};  // after its floor collision: slower than 0.01 m/s
  EXPECT_TRUE(beads.contacts.after_fixed_collision(s, 0, &floor_normal, false, 0.0, 0.0).empty());
  EXPECT_EQ(s.velocity[0], Vec2{});
  EXPECT_EQ(s.asleep[0], 1);
  // Stopped without a fixed partner to hold it (a pair collision), it sleeps at the end of the
  // step, when its contacts are found: B touches the floor.
  s.velocity[1] = {0.0, 0.004};
  beads.contacts.after_fixed_collision(s, 1, nullptr, false, 0.0, 0.0);
  EXPECT_EQ(s.velocity[1], Vec2{});
  EXPECT_EQ(s.asleep[1], 0);
  beads.contacts.end_step(s);
  EXPECT_EQ(s.asleep[1], 1);
  EXPECT_EQ(beads.contacts.counts().sleep_collisions, 2);
}

TEST(RestingContacts, ACascadeAtOneInstantIsSolvedAsOneGroupThatNoLongerApproaches) {
  // A wedged between the floor and B, which presses down on it: every collision of A at this
  // instant counts towards its cascade; past it the group {A, B} is solved, plastic, and the
  // particles to predict again are the group's.
  HandPlacedBeads beads(kColumnOfTwo);
  ParticleStore& s = beads.store;
  beads.contacts.begin_step(s, 1e-3);
  const Vec2 floor_normal = kUp;
  std::vector<std::size_t> group;
  for (int k = 0; k < 100 && group.empty(); ++k) {
    s.velocity[0] = {0.0, -0.5};
    s.velocity[1] = {0.0, -0.5};
    const auto solved =
        beads.contacts.after_fixed_collision(s, 0, &floor_normal, false, 1e-12 * k, 0.0);
    group.assign(solved.begin(), solved.end());
  }
  std::sort(group.begin(), group.end());
  EXPECT_EQ(group, (std::vector<std::size_t>{0, 1}));
  EXPECT_EQ(beads.contacts.counts().contact_groups, 1);
  // To the solve's tolerance: contacts closing slower than 1e-9 of the sleep speed are at rest.
  const double resting = beads.contacts.resting_approach();
  EXPECT_DOUBLE_EQ(resting, 1e-9 * 0.01);
  EXPECT_LE(-s.velocity[0].y, resting) << "A no longer approaches the floor";
  EXPECT_LE(s.velocity[0].y - s.velocity[1].y, resting) << "nor B A";
}

TEST(RestingContacts, ABeadThatStopsOnTheFloorSleepsThereAndCostsNoCollisions) {
  Simulation scene(sleeping_box_case(R"([{"position_m": [0.05, 0.01], "species": "bead"}])", 0.05));
  for (int k = 0; k < 100; ++k)
    scene.step();
  const ParticleStore& s = scene.particles();
  ASSERT_EQ(s.asleep[0], 1);
  EXPECT_EQ(s.velocity[0], Vec2{});
  EXPECT_NEAR(s.position[0].y, 5e-4, 1e-15);  // touching the floor
  const std::int64_t collisions = scene.tally().wall_collisions;
  for (int k = 0; k < 100; ++k)
    scene.step();
  EXPECT_EQ(scene.tally().wall_collisions, collisions) << "a sleeper is not kicked by gravity";
  // A checkpoint keeps it asleep.
  BinaryWriter out;
  scene.save(out);
  Simulation resumed(scene.spec());
  BinaryReader in(out.bytes());
  resumed.restore(in);
  EXPECT_EQ(resumed.particles().asleep[0], 1);
}

// Bead A falls 0.1 mm to the floor and sleeps; bead B, 3.4 mm above it, lands on it at
// sqrt(2 g 3.4 mm) = 0.26 m/s, with restitution 1 between beads.
const char* const kBeadOntoASleeper = R"([
    {"position_m": [0.05, 0.0006], "species": "bead"},
    {"position_m": [0.05, 0.0049], "species": "bead"}])";
const char* const kElasticBeads = R"("particle_particle": {"restitution": 1.0, "friction": 0.0},
    "particle_wall": {"restitution": 0.0, "friction": 0.0})";

TEST(RestingContacts, ASlowImpactBouncesOffASleeperAsOffAFixedSphere) {
  Simulation scene(sleeping_box_case(kBeadOntoASleeper, 0.5, kElasticBeads));
  double highest_upward = 0.0;
  for (int k = 0; k < 40; ++k) {
    scene.step();
    highest_upward = std::max(highest_upward, scene.particles().velocity[1].y);
  }
  const ParticleStore& s = scene.particles();
  EXPECT_EQ(s.asleep[0], 1);
  EXPECT_NEAR(s.position[0].y, 5e-4, 1e-15) << "the sleeper did not move";
  // Changed by the remedy: A's landing, which stopped it, and B's bounce off the sleeper.
  EXPECT_EQ(scene.tally().sleep_collisions, 2);
  // Restitution 1 off a body of infinite mass: B leaves at its impact speed, less a kick.
  EXPECT_NEAR(highest_upward, std::sqrt(2.0 * 9.81 * 3.4e-3), 0.015);
}

TEST(RestingContacts, AFastImpactWakesTheSleeperForABinaryCollision) {
  // Without the TC model, which would make A's floor contact just after B's impact elastic.
  Simulation scene(
      sleeping_box_case(kBeadOntoASleeper, 0.1,
                        std::string(kElasticBeads) + R"(, "collapse_remedy": {"kind": "none"})"));
  double highest_upward = 0.0;
  for (int k = 0; k < 40; ++k) {
    scene.step();
    highest_upward = std::max(highest_upward, scene.particles().velocity[1].y);
  }
  // Equal masses, restitution 1: B stops and A takes its velocity into the floor, where it
  // stops (restitution 0) and sleeps again; B then lands on it slowly and sleeps too.
  EXPECT_LT(highest_upward, 0.02) << "B stopped: it did not bounce off a fixed sphere";
  for (int k = 0; k < 100; ++k)
    scene.step();
  EXPECT_EQ(scene.particles().asleep[0], 1);
  EXPECT_EQ(scene.particles().asleep[1], 1);
  EXPECT_NEAR(scene.particles().position[1].y, 1.5e-3, 1e-12);
}

TEST(RestingContacts, ASleeperWhoseSupportIsKnockedAwayWakesAndFalls) {
  // A sleeps on the floor, B on A; C slides along the floor at 1 m/s and knocks A away.
  Simulation scene(sleeping_box_case(R"([
      {"position_m": [0.05, 0.0006], "species": "bead"},
      {"position_m": [0.05, 0.0018], "species": "bead"},
      {"position_m": [0.02, 0.0005], "velocity_m_s": [1, 0], "species": "bead"}])",
                                     0.05));
  for (int k = 0; k < 20; ++k)
    scene.step();
  ASSERT_EQ(scene.particles().asleep[0], 1);
  ASSERT_EQ(scene.particles().asleep[1], 1);
  EXPECT_NEAR(scene.particles().position[1].y, 1.5e-3, 1e-12) << "stacked";
  bool woke = false;
  for (int k = 0; k < 300; ++k) {
    scene.step();
    ASSERT_EQ(count_overlaps(scene), 0U) << "step " << k;
    woke = woke || scene.particles().asleep[1] == 0;
  }
  EXPECT_TRUE(woke);
  // It may slide on along the smooth floor, pushed by A.
  EXPECT_NEAR(scene.particles().position[1].y, 5e-4, 1e-12) << "B fell to the floor";
}

TEST(RestingContacts, WithSleepAPlasticColumnWithoutARemedyStacks) {
  // The column of the runaway test below, e = 0 without a collapse remedy, settles asleep.
  Simulation scene(test::preset_case("bouncing_column", R"({
      "collisions": {"particle_particle": {"restitution": 0.0}, "particle_wall": {"restitution": 0.0},
                     "collapse_remedy": {"kind": "none"}, "max_collisions_per_particle_per_step": 1000,
                     "sleep": {"speed_m_s": 0.01, "wake_speed_m_s": 0.05}}})"));
  while (scene.time() < 1.0)
    scene.step();
  const ParticleStore& s = scene.particles();
  std::vector<double> heights(s.position.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    heights[i] = s.position[i].y;
    EXPECT_EQ(s.asleep[i], 1) << i;
  }
  std::sort(heights.begin(), heights.end());
  for (std::size_t k = 0; k < heights.size(); ++k)
    EXPECT_NEAR(heights[k], (2.0 * static_cast<double>(k) + 1.0) * 5e-4, 1e-9) << k;
}

}  // namespace
}  // namespace riser
