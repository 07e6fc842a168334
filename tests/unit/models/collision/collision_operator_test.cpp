// The collision operator (sim/models/collision/collision_operator.cpp) over 1e5 random
// collisions: the invariants of docs/design.md section 2.1 (Wang and Mason 1992) to round-off.

#include "sim/models/collision/collision_operator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/core/rng.hpp"

namespace riser {
namespace {

struct Sphere {
  double radius;
  double mass;
  double inertia() const { return 0.4 * mass * radius * radius; }
  CollisionBody body(Vec2 velocity, double spin) const {
    return {velocity, spin, radius, 1.0 / mass};
  }
};

struct RandomCollision {
  Vec2 normal;
  Vec2 position_a;  // b is at the origin
  Sphere a, b;
  CollisionBody body_a, body_b;
  ContactCoefficients coefficients;
};

// An approaching pair in contact with random sizes, masses, velocities, spins and coefficients.
RandomCollision random_collision(Rng& rng) {
  RandomCollision c{};
  for (;;) {
    const double angle = rng.uniform(0.0, 2.0 * std::numbers::pi);
    c.normal = {std::cos(angle), std::sin(angle)};
    c.a = {rng.uniform(1e-4, 2e-3), 0.0};
    c.b = {rng.uniform(1e-4, 2e-3), 0.0};
    c.a.mass = rng.uniform(500.0, 5000.0) * c.a.radius * c.a.radius * c.a.radius * 4.19;
    c.b.mass = rng.uniform(500.0, 5000.0) * c.b.radius * c.b.radius * c.b.radius * 4.19;
    c.body_a = c.a.body({rng.uniform(-5, 5), rng.uniform(-5, 5)}, rng.uniform(-3e3, 3e3));
    c.body_b = c.b.body({rng.uniform(-5, 5), rng.uniform(-5, 5)}, rng.uniform(-3e3, 3e3));
    c.position_a = (c.a.radius + c.b.radius) * c.normal;
    c.coefficients = {rng.uniform(0.0, 1.0), rng.uniform(0.0, 1.5), rng.uniform(0.0, 1.0)};
    if (dot(contact_velocity(c.normal, c.body_a, c.body_b), c.normal) < 0.0) return c;
  }
}

double kinetic_energy(const Sphere& s, Vec2 v, double w) {
  return 0.5 * s.mass * norm_squared(v) + 0.5 * s.inertia() * w * w;
}

constexpr int kCollisions = 100000;

TEST(CollisionOperator, ConservesLinearAndPairAngularMomentum) {
  Rng rng(1, 0);
  for (int k = 0; k < kCollisions; ++k) {
    const RandomCollision c = random_collision(rng);
    const CollisionOutcome out = collide(c.normal, c.body_a, c.body_b, c.coefficients);
    const Vec2 before = c.a.mass * c.body_a.velocity + c.b.mass * c.body_b.velocity;
    const Vec2 after = c.a.mass * out.velocity_a + c.b.mass * out.velocity_b;
    const double scale = c.a.mass * norm(c.body_a.velocity) + c.b.mass * norm(c.body_b.velocity);
    ASSERT_NEAR(after.x, before.x, 1e-14 * scale);
    ASSERT_NEAR(after.y, before.y, 1e-14 * scale);
    // About the contact point... any point: take b's centre (the origin).
    const auto angular = [&](Vec2 va, double wa, Vec2 vb, double wb) {
      return c.a.inertia() * wa + c.a.mass * cross(c.position_a, va) + c.b.inertia() * wb +
             c.b.mass * cross(Vec2{}, vb);
    };
    const double l_before =
        angular(c.body_a.velocity, c.body_a.spin, c.body_b.velocity, c.body_b.spin);
    const double l_after = angular(out.velocity_a, out.spin_a, out.velocity_b, out.spin_b);
    const double l_scale = std::fabs(c.a.inertia() * c.body_a.spin) +
                           std::fabs(c.b.inertia() * c.body_b.spin) +
                           c.a.mass * norm(c.position_a) * norm(c.body_a.velocity);
    ASSERT_NEAR(l_after, l_before, 1e-13 * l_scale) << "collision " << k;
  }
}

TEST(CollisionOperator, ReversesNormalContactVelocityTimesRestitution) {
  Rng rng(2, 0);
  for (int k = 0; k < kCollisions; ++k) {
    const RandomCollision c = random_collision(rng);
    const CollisionOutcome out = collide(c.normal, c.body_a, c.body_b, c.coefficients);
    const double before = dot(contact_velocity(c.normal, c.body_a, c.body_b), c.normal);
    const CollisionBody a_after = c.a.body(out.velocity_a, out.spin_a);
    const CollisionBody b_after = c.b.body(out.velocity_b, out.spin_b);
    const double after = dot(contact_velocity(c.normal, a_after, b_after), c.normal);
    const double scale = norm(contact_velocity(c.normal, c.body_a, c.body_b));
    ASSERT_NEAR(after, -c.coefficients.restitution * before, 1e-13 * scale);
  }
}

TEST(CollisionOperator, StickingReversesTangentialContactVelocityTimesBeta0) {
  Rng rng(3, 0);
  int sticking = 0;
  int sliding = 0;
  for (int k = 0; k < kCollisions; ++k) {
    const RandomCollision c = random_collision(rng);
    const CollisionOutcome out = collide(c.normal, c.body_a, c.body_b, c.coefficients);
    const Vec2 v_c = contact_velocity(c.normal, c.body_a, c.body_b);
    const Vec2 slip = v_c - dot(v_c, c.normal) * c.normal;
    const CollisionBody a_after = c.a.body(out.velocity_a, out.spin_a);
    const CollisionBody b_after = c.b.body(out.velocity_b, out.spin_b);
    const Vec2 v_c_after = contact_velocity(c.normal, a_after, b_after);
    const Vec2 slip_after = v_c_after - dot(v_c_after, c.normal) * c.normal;
    if (out.sticking) {
      ++sticking;
      const double tolerance = 1e-12 * (norm(v_c) + 1.0);
      ASSERT_NEAR(slip_after.x, -c.coefficients.tangential_restitution * slip.x, tolerance);
      ASSERT_NEAR(slip_after.y, -c.coefficients.tangential_restitution * slip.y, tolerance);
    } else {
      ++sliding;
      // Sliding: the tangential impulse is mu times the normal impulse (eq 10), and the slip
      // keeps its direction (it is reduced, not reversed beyond -beta0).
      const double j_n = dot(out.impulse, c.normal);
      const Vec2 j_t = out.impulse - j_n * c.normal;
      ASSERT_NEAR(norm(j_t), c.coefficients.friction * j_n, 1e-12 * j_n);
      ASSERT_GT(dot(slip_after, slip),
                -c.coefficients.tangential_restitution * norm_squared(slip) * (1.0 + 1e-12));
    }
  }
  EXPECT_GT(sticking, kCollisions / 10);  // both branches are exercised
  EXPECT_GT(sliding, kCollisions / 10);
}

TEST(CollisionOperator, KineticEnergyNeverGrows) {
  Rng rng(4, 0);
  for (int k = 0; k < kCollisions; ++k) {
    const RandomCollision c = random_collision(rng);
    const CollisionOutcome out = collide(c.normal, c.body_a, c.body_b, c.coefficients);
    const double before = kinetic_energy(c.a, c.body_a.velocity, c.body_a.spin) +
                          kinetic_energy(c.b, c.body_b.velocity, c.body_b.spin);
    const double after = kinetic_energy(c.a, out.velocity_a, out.spin_a) +
                         kinetic_energy(c.b, out.velocity_b, out.spin_b);
    ASSERT_LE(after, before * (1.0 + 1e-12)) << "collision " << k;
  }
}

TEST(CollisionOperator, ElasticSmoothCollisionConservesEnergyExactly) {
  Rng rng(5, 0);
  for (int k = 0; k < 1000; ++k) {
    RandomCollision c = random_collision(rng);
    c.coefficients = {1.0, 0.0, 0.0};
    const CollisionOutcome out = collide(c.normal, c.body_a, c.body_b, c.coefficients);
    const double before = kinetic_energy(c.a, c.body_a.velocity, c.body_a.spin) +
                          kinetic_energy(c.b, c.body_b.velocity, c.body_b.spin);
    const double after = kinetic_energy(c.a, out.velocity_a, out.spin_a) +
                         kinetic_energy(c.b, out.velocity_b, out.spin_b);
    ASSERT_NEAR(after, before, 1e-12 * before);
    ASSERT_EQ(out.spin_a, c.body_a.spin);  // no friction, no torque
  }
}

TEST(CollisionOperator, RecedingContactIsLeftAlone) {
  const CollisionBody a{{1.0, 0.0}, 0.0, 1e-3, 1.0};
  const CollisionBody b{{0.0, 0.0}, 0.0, 1e-3, 1.0};
  const CollisionOutcome out = collide({1.0, 0.0}, a, b, {0.9, 0.3, 0.33});
  EXPECT_EQ(out.velocity_a, a.velocity);
  EXPECT_EQ(out.velocity_b, b.velocity);
}

TEST(CollisionOperator, HeadOnEqualMassesExchangeVelocitiesTimesRestitution) {
  // 1D: v_a' = ((1-e) v_a + (1+e) v_b) / 2 for equal masses.
  const CollisionBody a{{-2.0, 0.0}, 0.0, 1e-3, 1.0};
  const CollisionBody b{{1.0, 0.0}, 0.0, 1e-3, 1.0};
  const CollisionOutcome out = collide({1.0, 0.0}, a, b, {0.5, 0.3, 0.33});
  EXPECT_DOUBLE_EQ(out.velocity_a.x, (0.5 * -2.0 + 1.5 * 1.0) / 2.0);
  EXPECT_DOUBLE_EQ(out.velocity_b.x, (1.5 * -2.0 + 0.5 * 1.0) / 2.0);
}

TEST(CollisionOperator, WallIsAnInfiniteMassAtItsOwnVelocity) {
  // A particle falling at 1 m/s without spin onto a floor that slides at 1 m/s: friction
  // (sliding, since mu (1 + e) v_n 7/2 = 0.7 < 1 m/s of slip) drags it along at
  // mu (1 + e) v_n = 0.2 m/s and spins it, R w = 5/2 of that, counter-clockwise.
  const CollisionBody particle{{0.0, -1.0}, 0.0, 1e-3, 1.0 / 1e-6};
  const CollisionBody wall{{1.0, 0.0}, 0.0, 0.0, 0.0};
  const CollisionOutcome out = collide({0.0, 1.0}, particle, wall, {1.0, 0.1, 0.0});
  EXPECT_FALSE(out.sticking);
  EXPECT_DOUBLE_EQ(out.velocity_a.y, 1.0);
  EXPECT_NEAR(out.velocity_a.x, 0.2, 1e-15);
  EXPECT_NEAR(particle.radius * out.spin_a, 0.5, 1e-15);
  EXPECT_EQ(out.velocity_b, wall.velocity);
}

}  // namespace
}  // namespace riser
