#pragma once

// The return leg of a closed solids loop (case member solids_return; docs/operation.md): a delay
// line. Every particle that leaves through an outlet is held for delay_s, then inserted through
// the return opening with its id and species, placed where it would be had its centre come
// through the opening exactly delay_s after it left. A particle that finds no room waits (defer,
// and counts in the backlog), leaves the inventory (drop, counted) or stops the run (fail), as
// the feed's when_blocked says.

#include <cstdint>
#include <deque>
#include <optional>
#include <span>
#include <vector>

#include "sim/case/case.hpp"
#include "sim/core/binary_archive.hpp"
#include "sim/core/rng.hpp"
#include "sim/particles/opening.hpp"
#include "sim/step/collision_sequence.hpp"

namespace riser {

struct ReturnReport {
  std::int64_t returned = 0;
  std::int64_t dropped = 0;
  std::int64_t backlog = 0;  // due but waiting for room, after this step's insertions
  std::vector<std::int64_t> returned_by_species;
};

class ReturnLeg {
 public:
  explicit ReturnLeg(const Case& c);

  bool closed_loop() const { return solids_return_.has_value(); }

  // The delay of next.solids_return for the particles that leave from now on; those in transit
  // keep the time they are due.
  void steer(const Case& next);

  // Inserts the particles due by run_time (the start of the step); call between begin_step and
  // run of the collision sequence. Throws SimulationError for a blocked particle when
  // when_blocked is fail.
  ReturnReport insert(CollisionSequence& sequence, ParticleStore& store, double run_time, double dt,
                      bool check_overlap);

  // Takes in the step's departures through an outlet side; returns how many others left the
  // loop.
  std::int64_t take(std::span<const Departure> departures);

  // Particles in the leg, the backlog among them.
  std::int64_t size() const { return static_cast<std::int64_t>(transit_.size()); }

  // What changes as the loop runs: the particles in transit and the random stream.
  void save(BinaryWriter& out) const;
  void restore(BinaryReader& in);

 private:
  // Whether a departure through `side` enters the leg.
  bool returns_through(Side side) const;

  // Words of one width, so that a checkpoint holds no padding.
  struct InTransit {
    std::uint64_t id = 0;
    std::uint64_t species = 0;
    double due_s = 0.0;  // when it comes through the opening: the time it left plus the delay
  };

  std::optional<SolidsReturn> solids_return_;
  std::vector<Species> species_;
  std::vector<std::uint8_t> outlet_sides_;  // by Side: 1 where departures enter the leg
  Opening opening_{};
  std::deque<InTransit> transit_;   // in the order they are due
  std::vector<InTransit> waiting_;  // work array of insert: the due that found no room
  Rng rng_;
};

}  // namespace riser
