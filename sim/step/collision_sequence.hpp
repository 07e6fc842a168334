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
#include <optional>
#include <span>
#include <vector>

#include "sim/core/binary_archive.hpp"
#include "sim/events/event_queue.hpp"
#include "sim/models/collision/collision_operator.hpp"
#include "sim/particles/neighbour_grid.hpp"
#include "sim/particles/particle_model.hpp"
#include "sim/particles/particle_store.hpp"
#include "sim/step/contact_geometry.hpp"
#include "sim/step/resting_contacts.hpp"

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
  // RestingContactCounts of collisions.sleep.
  std::int64_t sleep_collisions = 0;
  std::int64_t contact_groups = 0;
  // Collisions the collapse remedy (collisions.collapse_remedy) made elastic in the normal
  // direction, of particles and walls.
  std::int64_t remedy_collisions = 0;
  std::int64_t sleeping = 0;  // particles asleep at the end of the step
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
  // The geometry and the resting contacts refer to the sequence's own search grid.
  CollisionSequence(const CollisionSequence&) = delete;
  CollisionSequence& operator=(const CollisionSequence&) = delete;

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
  // The restitution of a collision after the collapse remedy, counted when the remedy changed it.
  double remedied_restitution(double restitution, double since_a, double since_b,
                              double approach_speed);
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
  void leave(ParticleStore& s, std::size_t i, Side side, double time_s);
  void cross_cell(ParticleStore& s, std::size_t i, double now);
  void count_collision(const ParticleStore& s, std::size_t i, double now, double run_time);
  // Predicts again the particles of a contact group the resting contacts solved; whether
  // there were any.
  bool predict_group(ParticleStore& s, std::span<const std::size_t> group, double now);

  const ParticleModel& model_;
  int threads_ = 1;
  NeighbourGrid grid_;
  ContactGeometry geometry_;
  std::optional<RestingContacts> resting_;  // with collisions.sleep
  EventQueue queue_;
  std::vector<std::int64_t> collisions_in_step_;
  SequenceReport report_;
  double resting_approach_ = 0.0;    // m/s: pair_collision_time's resting_approach
  std::vector<Event> first_events_;  // work array of predict_all_by_pairs
  bool predictions_kept_ = false;
  double dt_of_kept_ = 0.0;  // the step the kept events were predicted in, still to be elapsed
};

}  // namespace riser
