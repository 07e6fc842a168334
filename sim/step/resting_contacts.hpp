#pragma once

// collisions.sleep as a model of its own: the resting contacts of a dense bed, which binary
// collisions alone resolve only by an endless cascade. Three remedies work together (sleep.hpp,
// contact_group.hpp, docs/design.md section 2.3):
// - a particle slower than the sleep speed after a collision stops;
// - a stopped particle held by supports below it sleeps: a fixed partner of infinite mass, as a
//   wall is, until an impact or a force it cannot hold against wakes it;
// - a cascade of more than kCascade collisions of one particle at one instant is solved at once,
//   as the impulses of the group of particles in contact with it.
// The collision sequence calls its hooks: begin_step, before and after each collision, and
// end_step. The force stages ask one question, holds(). A step allocates nothing once the work
// arrays have grown to the largest particle count and contact group seen.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "sim/models/collision/contact_group.hpp"
#include "sim/step/contact_geometry.hpp"

namespace riser {

struct RestingContactCounts {
  // The collisions the model changed: those with a sleeper, those after which a particle
  // stopped, and the contacts of each solved group.
  std::int64_t sleep_collisions = 0;
  std::int64_t contact_groups = 0;  // groups whose impulses were solved at once
};

class RestingContacts {
 public:
  // The model must have collisions.sleep.
  explicit RestingContacts(const ContactGeometry& geometry);

  // Whether sleeper i stays asleep under a change of its velocity (the force stages' kicks):
  // while the change leans into its supports, they take it. An awake particle is not held.
  static bool holds(const ParticleStore& s, std::size_t i, Vec2 velocity_change, Vec2 up) {
    return s.asleep[i] != 0 && within_support_cone(velocity_change, -up);
  }

  // Contacts approaching slower than this are at rest (pair_collision_time's resting_approach).
  double resting_approach() const { return resting_approach_; }
  const RestingContactCounts& counts() const { return counts_; }

  // Hook, at the start of a step of n particles of length dt, at time 0: wakes the sleepers
  // whose supports are gone and clears the counts.
  void begin_step(ParticleStore& s, double dt);

  // Hook, before a collision of awake particle `awake` with sleeper `sleeper`, whose contact
  // normal from the sleeper to it is `normal`: whether the sleeper holds as a fixed partner (the
  // impact no faster than the wake speed, counted as a collision the model changed); if not, it
  // wakes with every sleeper it supports, and the collision is an ordinary one.
  bool sleeper_holds(ParticleStore& s, std::size_t awake, std::size_t sleeper, Vec2 normal);

  // Hooks, after a collision at `now` of particles i and j, or of particle i with a fixed
  // partner (a wall or a sleeper, `with_sleeper`): stop the slow particles and solve the contact
  // group of a cascade. `support` is the normal from a fixed partner that can hold i (a wall at
  // rest or a sleeper), null otherwise; a particle it holds sleeps on it at once. They return a
  // solved group, which the caller predicts again instead of the colliding particles, or
  // nothing.
  std::span<const std::size_t> after_pair_collision(ParticleStore& s, std::size_t i, std::size_t j,
                                                    double now, double run_time);
  std::span<const std::size_t> after_fixed_collision(ParticleStore& s, std::size_t i,
                                                     const Vec2* support, bool with_sleeper,
                                                     double now, double run_time);

  // Hook, at the end of a step, every particle synced to its end: puts to sleep the particles
  // stopped on a support. Resting on one another, they may never meet a sleeper in a collision.
  void end_step(ParticleStore& s);

  // Wakes sleeper i and, in turn, every sleeper it supports.
  void wake(ParticleStore& s, std::size_t i);

 private:
  // Stops particle i if it is slower than the sleep speed, asleep if `support` holds it from
  // below. Returns whether it stopped.
  bool stop_if_slow(ParticleStore& s, std::size_t i, const Vec2* support, double now);
  // Whether particle i has now been in more than kCascade collisions at this one instant.
  bool in_cascade(std::size_t i, double now);
  // Solves the impulses of the group of particles in contact with particle i at once.
  void resolve_contact_group(ParticleStore& s, std::size_t i, double now, double run_time);
  // Whether sleeper i still rests on a fixed wall or on another sleeper.
  bool supported(const ParticleStore& s, std::size_t i) const;

  const ContactGeometry& geometry_;
  const ParticleModel& model_;
  double resting_approach_;
  double dt_ = 0.0;
  RestingContactCounts counts_;
  // Per particle: the start of the instant of its last collisions, and how many it had in it.
  std::vector<double> instant_;
  std::vector<std::int32_t> at_instant_;
  std::vector<std::size_t> wake_stack_;  // work array of wake and end_step
  // Work arrays of resolve_contact_group.
  std::vector<std::size_t> group_;
  std::vector<std::uint8_t> in_group_;
  std::vector<std::int64_t> body_slot_;  // -1 outside resolve_contact_group
  std::vector<std::size_t> body_particle_;
  std::vector<GroupBody> bodies_;
  std::vector<GroupContact> contacts_;
  std::vector<GroupImpulse> impulses_;
};

}  // namespace riser
