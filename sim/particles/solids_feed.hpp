#pragma once

// The continuous solids feed (paper section 4: "the inlet solid flux was set constant"): each
// step inserts the particles due at the case's rate through the feed opening, at random places
// free of overlap, in the strip the entering stream sweeps in one step.

#include <cstdint>
#include <optional>
#include <vector>

#include "sim/case/case.hpp"
#include "sim/core/binary_archive.hpp"
#include "sim/core/rng.hpp"
#include "sim/particles/opening.hpp"
#include "sim/step/collision_sequence.hpp"

namespace riser {

// Attempts at a free place for one fed particle before it counts as blocked.
inline constexpr int kFeedAttempts = 20;

struct FeedReport {
  std::int64_t fed = 0;
  std::int64_t dropped = 0;
  std::int64_t backlog = 0;  // particles due but waiting for room (when_blocked = defer)
  std::vector<std::int64_t> fed_by_species;
};

class SolidsFeed {
 public:
  explicit SolidsFeed(const Case& c);

  double particles_per_s() const { return rate_; }

  // The rate and entry velocity of next.feed from `time_s` on; the particles due until then
  // stay due (the count due is piecewise linear in time, kept from the last change).
  void steer(const Case& next, double time_s);

  // Inserts the particles due in [run_time, run_time + dt]; call between begin_step and run of
  // the collision sequence. Throws SimulationError for a blocked particle when when_blocked is
  // fail.
  FeedReport insert(CollisionSequence& sequence, ParticleStore& store, double run_time, double dt,
                    bool check_overlap);

  std::int64_t backlog() const { return backlog_; }

  // What changes as the feed runs: the count released, the backlog and the random stream.
  void save(BinaryWriter& out) const;
  void restore(BinaryReader& in);

 private:
  // Particles per second of a feed through this feed's opening.
  double rate_of(const Feed& feed) const;

  std::optional<Feed> feed_;
  std::vector<Species> species_;
  std::vector<double> cumulative_fractions_;  // by species index
  Opening opening_{};
  double mean_mass_ = 0.0;  // of a fed particle, by the number fractions (kg)
  double rate_ = 0.0;
  // The count due is anchor_due_ + rate_ (t - anchor_s_) for t after the anchor: the feed's
  // start at first, the time of the last change after steering.
  double anchor_s_ = 0.0;
  double anchor_due_ = 0.0;
  std::int64_t released_ = 0;  // particles that have come due so far
  std::int64_t backlog_ = 0;
  Rng rng_;
};

}  // namespace riser
