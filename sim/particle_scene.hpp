#pragma once

// The particle half of the simulator: the particles, their feed and return leg, the collision
// sequence, the tally of what entered and left, and the clock. It has no step of its own:
// Simulation::step drives its phases for every case, with or without gas (begin_step, then the
// forces of stage 1, then run_sequence and end_step), so that a particle-only scene runs the code a
// riser runs.

#include <array>
#include <cstdint>
#include <vector>

#include "sim/case/case.hpp"
#include "sim/core/binary_archive.hpp"
#include "sim/particles/particle_model.hpp"
#include "sim/particles/particle_store.hpp"
#include "sim/particles/return_leg.hpp"
#include "sim/particles/solids_feed.hpp"
#include "sim/step/collision_sequence.hpp"

namespace riser {

// Particles that entered and left over the run so far.
struct ParticleTally {
  std::vector<std::int64_t> fed;  // by species
  // By species, then origin: the exits, so that a particle of a closed loop counts at each pass.
  std::vector<std::array<std::int64_t, kParticleOrigins>> left;
  std::vector<std::int64_t> returned;  // by species, through the return opening
  std::int64_t dropped = 0;            // fed particles dropped for want of room
  std::int64_t return_dropped = 0;     // returning particles dropped for want of room
  // With a closed loop: particles that left through a side that does not return them.
  std::int64_t left_the_loop = 0;
  std::int64_t pair_collisions = 0;
  std::int64_t wall_collisions = 0;
  std::int64_t sleep_collisions = 0;  // changed by collisions.sleep (SequenceReport)
};

class ParticleScene {
 public:
  // Scenes this large sort their particles by search cell every kSortInterval steps, so that
  // neighbours sit near each other in memory (measured: 2x faster steps at 1e6 particles;
  // below about 1e5 the arrays fit the caches and sorting does not pay).
  static constexpr std::size_t kSortFrom = 50000;
  static constexpr std::int64_t kSortInterval = 20;

  // Places the initial particles; throws SimulationError when a bed cannot be placed.
  // `threads`: those the collision sequence may use (CollisionSequence).
  explicit ParticleScene(const Case& c, int threads = 1);
  // The feed's and the return leg's steerable members of `next`, from `time_s` on.
  void steer(const Case& next, double time_s);
  // The collision sequence refers to the model, so a scene stays where it was built.
  ParticleScene(const ParticleScene&) = delete;
  ParticleScene& operator=(const ParticleScene&) = delete;

  // The particles that entered at the start of a step.
  struct Entries {
    FeedReport feed;
    ReturnReport returned;
  };

  // The phases of a step around its forces; `velocities_changed` says whether the forces changed
  // any velocity (if not, the collision sequence keeps its predictions).
  Entries begin_step();
  SequenceReport run_sequence(bool velocities_changed);
  void end_step(const FeedReport& feed, const ReturnReport& returned,
                const SequenceReport& sequence);

  ParticleStore& mutable_particles() { return store_; }

  // The complete state between steps (particles, feed, tally, clock), for checkpoints.
  void save(BinaryWriter& out) const;
  void restore(BinaryReader& in);

  const ParticleStore& particles() const { return store_; }
  const ParticleModel& model() const { return model_; }
  const ParticleTally& tally() const { return tally_; }
  const ReturnLeg& return_leg() const { return return_leg_; }
  const SolidsFeed& feed() const { return feed_; }
  double time() const { return time_; }
  std::int64_t steps() const { return steps_; }
  double dt() const { return dt_; }

 private:
  template <typename Archive, typename Scene>
  static void transfer(Archive& archive, Scene& scene);

  ParticleModel model_;
  ParticleStore store_;
  CollisionSequence sequence_;
  SolidsFeed feed_;
  ReturnLeg return_leg_;
  ParticleTally tally_;
  double dt_;
  double time_ = 0.0;
  std::int64_t steps_ = 0;
};

}  // namespace riser
