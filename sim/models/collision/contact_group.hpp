#pragma once

// Impulses of a group of particles in lasting contact, solved together (collisions.sleep;
// docs/particles.md). Where a grain is wedged between neighbours, a sequence of binary
// collisions at one instant can go on without end: each collision sends a little of the
// approach on to another contact, and elastic collisions of the TC model keep it alive. Contact
// dynamics (Moreau 1988, Jean 1999, Comput. Methods Appl. Mech. Eng. 177, 235) treats such
// contacts as unilateral constraints: one set of impulses for all of them, plastic in the
// normal direction (a lasting contact does not bounce), with Coulomb friction (|J_t| <= mu J_n),
// by projected Gauss-Seidel sweeps. Afterwards no contact of the group approaches, to the
// tolerance asked, so the cascade ends.

#include <cstdint>
#include <vector>

#include "sim/core/vec2.hpp"

namespace riser {

struct GroupBody {
  Vec2 velocity;
  double spin = 0.0;
  double radius = 0.0;
  double inverse_mass = 0.0;  // 0: fixed (a sleeper)
};

struct GroupContact {
  std::uint32_t a = 0;
  std::int64_t b = -1;  // index of the other body, or -1 for a wall
  Vec2 normal;          // unit, from b (or the wall) towards a
  Vec2 wall_velocity;   // b = -1: the wall surface's velocity
  double friction = 0.0;
};

// The impulse a contact has accumulated over the sweeps, along its normal and its tangent.
struct GroupImpulse {
  double normal = 0.0;
  double tangential = 0.0;
};

struct GroupSolveReport {
  int sweeps = 0;
  double largest_approach_m_s = 0.0;  // of any contact after the last sweep
};

// Changes the bodies' velocities and spins by the contact impulses; sweeps until no contact
// approaches faster than `tolerance_m_s`, at most `max_sweeps` times. `impulse` is work space,
// one per contact on return.
GroupSolveReport solve_contact_group(std::vector<GroupBody>& bodies,
                                     const std::vector<GroupContact>& contacts,
                                     std::vector<GroupImpulse>& impulse, int max_sweeps,
                                     double tolerance_m_s);

}  // namespace riser
