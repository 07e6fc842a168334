#pragma once

// When a resting particle sleeps and wakes (collisions.sleep; docs/design.md section 2.3). A
// sleeper is held by supports below it: a fixed wall or another sleeper whose contact lies
// within the support cone, kSupportConeCosine of the upward direction (60 degrees), as a heap
// holds a grain whose contact normals lean less than that. Within the event-driven sequence a
// sleeper is a partner of infinite mass at rest, as a wall is (paper section 2.1: "the mass of
// particle b is infinitely large and the velocity vectors are all set equal to zero"), so the
// sleeping part of a bed costs no collisions, where each gravity kick of an awake bed costs a
// cascade (the remedy of DynamO's sleeping particles; Bannerman, Sargant and Lue 2011,
// J. Comput. Chem. 32, 3329).

#include "sim/core/vec2.hpp"

namespace riser {

inline constexpr double kSupportConeCosine = 0.5;
// Two particles touch, for supports, wakes and contact groups, to within this fraction of their
// contact distance (a particle rests at the distance of the collision that stopped it, exact to
// round-off).
inline constexpr double kTouchingGap = 1e-6;

// Whether `direction` (from a support to the particle it holds, or of the force it must hold
// against) lies within the cone about `axis` (a unit vector).
inline bool within_support_cone(Vec2 direction, Vec2 axis) {
  return dot(direction, axis) >= kSupportConeCosine * norm(direction);
}

// Whether a particle's centre is at rest to within `speed`. Its spin does not count: a grain
// wedged between partners can keep spinning at a few centimetres a second of surface speed
// while its centre has all but stopped (measured in the plastic rough bed), and stopping it
// takes the spin too.
inline bool slow_enough(Vec2 velocity, double speed) {
  return norm(velocity) < speed;
}

}  // namespace riser
