#pragma once

// Stage 2 of a time step: free flight over dt with the event-driven sequence of binary
// collisions (paper section 2.2, "collision step and free flight step"). Velocities were already
// changed by the forces of stage 1; particles now move on straight lines, collide with each
// other and with walls in time order, wrap through periodic sides and leave through sides that
// remove them. Each particle holds one predicted event; an event is stale when its partner's
// motion changed since, and only the particles whose motion changes are predicted again.
// Predictions outlive the step: where nothing changed the particles' motion between two steps
// (no force, no particle fed, none removed, none reordered) the next step goes on with the
// events already predicted, so a step boundary costs a sync, not a prediction of every
// particle.

#include <array>
#include <cstdint>
#include <vector>

#include "sim/core/binary_archive.hpp"
#include "sim/events/event_queue.hpp"
#include "sim/models/collision/collision_operator.hpp"
#include "sim/particles/neighbour_grid.hpp"
#include "sim/particles/particle_model.hpp"
#include "sim/particles/particle_store.hpp"

namespace riser {

// A particle that left through a removing side.
struct Departure {
  std::uint64_t id = 0;
  std::uint8_t species = 0;
  ParticleOrigin origin = ParticleOrigin::initial;
  Side side = Side::top;
  double time_s = 0.0;     // when its centre crossed the side, since the start of the run
  double entered_s = 0.0;  // when it entered the riser (ParticleStore::entered_s)
};

struct SequenceReport {
  std::int64_t pair_collisions = 0;
  std::int64_t wall_collisions = 0;
  std::int64_t cell_crossings = 0;
  std::int64_t stale_events = 0;
  std::int64_t most_collisions_of_one_particle = 0;
  // The collisions that collisions.sleep changed: those with a sleeper (a partner of infinite
  // mass at rest) and those after which a particle was stopped.
  std::int64_t sleep_collisions = 0;
  std::int64_t contact_groups = 0;  // groups whose impulses were solved at once
  std::int64_t sleeping = 0;        // particles asleep at the end of the step
  // Particles that left through a removing side: [species][origin], and each in the order it
  // left.
  std::vector<std::array<std::int64_t, kParticleOrigins>> left;
  std::vector<Departure> departures;
};

class CollisionSequence {
 public:
  // `threads` share the predictions of each particle's own events at the start of a step (the
  // rest of the sequence is serial); the result is the same for any count.
  explicit CollisionSequence(const ParticleModel& model, int threads = 1);

  // Orders the particles by search cell, so that neighbours sit near each other in memory.
  void sort_by_cell(ParticleStore& store);

  // Bins the particles for the step; new particles may then be placed with is_free and insert.
  void begin_step(const ParticleStore& store);
  bool is_free(const ParticleStore& store, Vec2 position, double radius) const;
  std::size_t insert(ParticleStore& store, const NewParticle& particle);

  // Flight and collisions from run_time to run_time + dt; removed particles are dropped at the
  // end. `velocities_changed`: whether anything changed a velocity since the last step (the
  // forces of stage 1); if not, and nothing else changed, the predictions are kept. Throws
  // SimulationError when a particle exceeds the runaway guard.
  SequenceReport run(ParticleStore& store, double run_time, double dt, bool velocities_changed);

  // Whether the next step can go on with the present predictions (for tests and reports).
  bool predictions_kept() const { return predictions_kept_; }

  // The predictions and the cell lists, for checkpoints, so that a resumed run makes the same
  // choices as one that went on.
  void save(BinaryWriter& out) const;
  void restore(BinaryReader& in);

 private:
  void sync(ParticleStore& s, std::size_t i, double now) const;
  Vec2 position_at(const ParticleStore& s, std::size_t j, double now) const;
  Vec2 minimum_image(Vec2 r) const;
  // Predicts particle i's earliest event from `now` and queues it.
  void predict(ParticleStore& s, std::size_t i, double now);
  Event earliest_event(ParticleStore& s, std::size_t i, double now) const;
  // The earliest of particle i's events that involve no other particle: walls, exits, leaving
  // its search cell.
  Event earliest_own_event(const ParticleStore& s, std::size_t i, double now) const;
  // Every particle's earliest event at the start of a step, each neighbouring pair met once;
  // the events are placed in the queue, which the caller orders.
  void predict_all_by_pairs(ParticleStore& s);
  void collide_pair(ParticleStore& s, std::size_t i, std::size_t j, double now, double run_time);
  void collide_wall(ParticleStore& s, std::size_t i, Side side, double now, double run_time);
  // Particle i (awake) against sleeper j, a partner of infinite mass at rest.
  void collide_with_sleeper(ParticleStore& s, std::size_t i, std::size_t j, double now,
                            double run_time);
  // A body that does not move in the collision: a wall or a sleeper.
  struct FixedPartner {
    Vec2 normal;  // from it towards the particle
    CollisionBody body;
    ContactCoefficients contact;
    bool holds = false;    // it can hold a sleeper (a wall at rest, a sleeper)
    bool sleeper = false;  // counted as a pair collision changed by collisions.sleep
  };
  // Particle i (synced to `now`) against a fixed partner, then its stop or sleep, a contact
  // group if it is in a cascade, and its next event.
  void collide_with_fixed(ParticleStore& s, std::size_t i, const FixedPartner& partner, double now,
                          double run_time);
  // With collisions.sleep, stops particle i if it is slower than the sleep speed after a
  // collision, and puts it to sleep if `support` (the normal from a fixed partner to it, null
  // for a partner that moves) holds it from below. Returns whether it stopped.
  bool stop_if_slow(ParticleStore& s, std::size_t i, const Vec2* support, double now);
  // Wakes sleeper i and, in turn, every sleeper it supports.
  void wake(ParticleStore& s, std::size_t i);
  // Whether sleeper i still rests on a fixed wall or on another sleeper.
  bool supported(const ParticleStore& s, std::size_t i) const;
  // visit(j) for every particle j of the 3 x 3 block of cells around particle i, but i.
  template <typename Visit>
  void for_each_neighbour(std::size_t i, Visit&& visit) const;
  // visit(side, behaviour) for every reflecting side particle i touches (kTouchingGap).
  template <typename Visit>
  void for_each_wall_touching(const ParticleStore& s, std::size_t i, Visit&& visit) const;
  // r_a - r_b at `now`, and whether a and b touch then (kTouchingGap).
  Vec2 offset_at(const ParticleStore& s, std::size_t a, std::size_t b, double now) const;
  bool touching(const ParticleStore& s, std::size_t a, std::size_t b, double now) const;
  // Wakes the sleepers whose supports are gone.
  void wake_unsupported(ParticleStore& s);
  // At the end of a step, puts to sleep the particles stopped (stop_if_slow, a jammed contact
  // group) on a support: resting on one another, they may never meet a sleeper in a collision.
  void sleep_stopped(ParticleStore& s);
  void leave(ParticleStore& s, std::size_t i, Side side, double time_s);
  void cross_cell(ParticleStore& s, std::size_t i, double now);
  void count_collision(const ParticleStore& s, std::size_t i, double now, double run_time);
  // With collisions.sleep: after a collision of particle i at `now`, whether it has now been in
  // more than kCascade collisions at this one instant (a cascade among lasting contacts).
  bool in_cascade(std::size_t i, double now);
  // Solves the impulses of the group of particles in contact with particle i at once
  // (contact_group.hpp) and predicts their events again.
  void resolve_contact_group(ParticleStore& s, std::size_t i, double now, double run_time);

  const ParticleModel& model_;
  int threads_ = 1;
  NeighbourGrid grid_;
  EventQueue queue_;
  std::vector<std::int64_t> collisions_in_step_;
  SequenceReport report_;
  double resting_approach_;              // m/s: pair_collision_time's resting_approach
  std::vector<Event> first_events_;      // work array of predict_all_by_pairs
  std::vector<std::size_t> wake_stack_;  // work array of wake and sleep_stopped
  double dt_ = 0.0;                      // of the step running
  // Per particle: the start of the instant of its last collisions, and how many it had in it.
  std::vector<double> instant_;
  std::vector<std::int32_t> at_instant_;
  std::vector<std::size_t> group_;  // work arrays of resolve_contact_group
  std::vector<std::uint8_t> in_group_;
  std::vector<std::int64_t> body_slot_;  // -1 outside resolve_contact_group
  std::vector<std::size_t> body_particle_;
  bool predictions_kept_ = false;
  double dt_of_kept_ = 0.0;  // the step the kept events were predicted in, still to be elapsed
};

}  // namespace riser
