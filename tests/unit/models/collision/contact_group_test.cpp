// The contact-group solve (sim/models/collision/contact_group.cpp): projected Gauss-Seidel on
// plastic unilateral contacts with Coulomb friction (Moreau 1988; Jean 1999). Checked against
// closed forms: a grain pressed into a wall keeps its tangential velocity when smooth and rolls
// at 5/7 of it when rough enough to stick (the rough-sphere result, I = 2/5 m R^2); a chain of
// touching grains closing in one dimension moves as one body with its momentum kept (Newton's
// third law, the plastic limit of the inelastic collapse the group solve replaces); and a
// grain wedged between two fixed spheres stops approaching them. Tolerances are round-off or
// the solve's own tolerance.

#include "sim/models/collision/contact_group.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace riser {
namespace {

constexpr double kRadius = 0.35e-3;
constexpr double kInverseMass = 1.0 / 4.76e-7;  // a 0.7 mm sand grain

TEST(ContactGroup, ASmoothGrainPressedIntoAWallKeepsItsTangentialVelocity) {
  std::vector<GroupImpulse> impulses;
  std::vector<GroupBody> bodies = {{{0.3, -1.0}, 0.0, kRadius, kInverseMass}};
  const std::vector<GroupContact> contacts = {{0, -1, {0.0, 1.0}, {}, 0.0}};
  const GroupSolveReport report = solve_contact_group(bodies, contacts, impulses, 100, 1e-12);
  EXPECT_LE(report.largest_approach_m_s, 1e-12);
  EXPECT_NEAR(bodies[0].velocity.x, 0.3, 1e-15);
  EXPECT_NEAR(bodies[0].velocity.y, 0.0, 1e-15);
  EXPECT_EQ(bodies[0].spin, 0.0);
}

TEST(ContactGroup, ARoughGrainSticksAndRollsAtFiveSeventhsOfItsSlidingSpeed) {
  std::vector<GroupImpulse> impulses;
  // mu = 1 holds the tangential impulse 2/7 m v_t (< mu m v_n): the contact point stops,
  // v_t' = 5/7 v_t and the grain rolls, v_t' = -R omega' (omega counter-clockwise positive).
  std::vector<GroupBody> bodies = {{{0.3, -1.0}, 0.0, kRadius, kInverseMass}};
  const std::vector<GroupContact> contacts = {{0, -1, {0.0, 1.0}, {}, 1.0}};
  solve_contact_group(bodies, contacts, impulses, 100, 1e-12);
  EXPECT_NEAR(bodies[0].velocity.x, 0.3 * 5.0 / 7.0, 1e-12);
  EXPECT_NEAR(bodies[0].velocity.y, 0.0, 1e-15);
  EXPECT_NEAR(bodies[0].velocity.x + kRadius * bodies[0].spin, 0.0, 1e-12) << "rolling";
}

TEST(ContactGroup, AClosingChainMovesAsOneBodyWithItsMomentum) {
  std::vector<GroupImpulse> impulses;
  // Three touching grains on a line at 1, 0 and -0.5 m/s: plastic contacts leave them at the
  // mean, 1/6 m/s, however the sweeps order them.
  std::vector<GroupBody> bodies = {{{1.0, 0.0}, 0.0, kRadius, kInverseMass},
                                   {{0.0, 0.0}, 0.0, kRadius, kInverseMass},
                                   {{-0.5, 0.0}, 0.0, kRadius, kInverseMass}};
  // Normals from b towards a: body 1 lies right of body 0, body 2 right of body 1.
  const std::vector<GroupContact> contacts = {{1, 0, {1.0, 0.0}, {}, 0.0},
                                              {2, 1, {1.0, 0.0}, {}, 0.0}};
  const GroupSolveReport report = solve_contact_group(bodies, contacts, impulses, 1000, 1e-12);
  EXPECT_LE(report.largest_approach_m_s, 1e-12);
  for (const GroupBody& b : bodies)
    EXPECT_NEAR(b.velocity.x, 1.0 / 6.0, 1e-11);
}

TEST(ContactGroup, AGrainWedgedBetweenTwoFixedSpheresStopsApproachingThem) {
  std::vector<GroupImpulse> impulses;
  // Fixed spheres left and right, their contact normals 30 degrees above the horizontal; the
  // grain falls at 0.1 m/s into the gap and must stop (smooth contacts, by symmetry).
  const double c = std::cos(std::numbers::pi / 6.0);
  const double s = std::sin(std::numbers::pi / 6.0);
  std::vector<GroupBody> bodies = {
      {{0.0, -0.1}, 0.0, kRadius, kInverseMass}, {{}, 0.0, kRadius, 0.0}, {{}, 0.0, kRadius, 0.0}};
  const std::vector<GroupContact> contacts = {{0, 1, {c, s}, {}, 0.0}, {0, 2, {-c, s}, {}, 0.0}};
  const GroupSolveReport report = solve_contact_group(bodies, contacts, impulses, 1000, 1e-12);
  EXPECT_LE(report.largest_approach_m_s, 1e-12);
  EXPECT_NEAR(bodies[0].velocity.x, 0.0, 1e-12);
  EXPECT_NEAR(bodies[0].velocity.y, 0.0, 1e-12);
  EXPECT_EQ(bodies[1].velocity, Vec2{}) << "fixed";
}

}  // namespace
}  // namespace riser
