#pragma once

// The hard-sphere collision operator of Wang and Mason (1992), paper section 2.1, eqs 1-10 with
// the corrections in docs/paper.md: spheres (I = 2/5 m R^2) moving in the plane, normal restitution
// e, Coulomb friction mu and tangential restitution beta0, with a sticking and a sliding branch.
// A wall is a body of infinite mass (inverse mass 0) whose surface moves at its own velocity.

#include "sim/core/vec2.hpp"

namespace riser {

struct ContactCoefficients {
  double restitution = 1.0;             // e
  double friction = 0.0;                // mu
  double tangential_restitution = 0.0;  // beta0
};

struct CollisionBody {
  Vec2 velocity;
  double spin = 0.0;          // about the normal of the plane, counter-clockwise positive
  double radius = 0.0;        // 0 for a wall
  double inverse_mass = 0.0;  // 0 for a wall
};

struct CollisionOutcome {
  Vec2 velocity_a;
  Vec2 velocity_b;
  double spin_a = 0.0;
  double spin_b = 0.0;
  Vec2 impulse;  // J, on a; b receives -J
  bool sticking = false;
};

// Collision of a and b with unit normal n = (r_a - r_b)/|r_a - r_b| (paper eq 1). A wall has
// n pointing into the domain. Only an approaching contact (v_c . n < 0) changes anything.
CollisionOutcome collide(Vec2 normal, const CollisionBody& a, const CollisionBody& b,
                         const ContactCoefficients& coefficients);

// The same collision for smooth spheres (mu = 0): only the normal impulse of eq 7, spins
// untouched. Used when no contact of a case has friction.
CollisionOutcome collide_smooth(Vec2 normal, const CollisionBody& a, const CollisionBody& b,
                                double restitution);

// Velocity of a's surface relative to b's at the contact point (eq 4, with the plus between the
// spin terms that the surface velocities give).
Vec2 contact_velocity(Vec2 normal, const CollisionBody& a, const CollisionBody& b);

}  // namespace riser
