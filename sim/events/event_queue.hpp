#pragma once

// The future-event list of the collision sequence: one entry per particle, holding that
// particle's earliest predicted event, in an indexed binary min-heap ordered by (time, particle)
// so that ties resolve the same way every run. Updating a particle's entry costs O(log N). Only
// the events at or before a horizon (the end of the step) are in the heap: in a riser most
// particles meet nothing within a step, and ordering them would cost most of the queue's time.
// The order of the events in the heap is total, so which one comes first does not depend on
// what else the heap holds.

#include <cstdint>
#include <limits>
#include <vector>

namespace riser {

enum class EventKind : std::uint8_t { none, pair, wall, exit, cell_crossing };

struct Event {
  double time = std::numeric_limits<double>::infinity();
  EventKind kind = EventKind::none;
  std::uint8_t detail = 0;          // the side of a wall or exit event
  std::uint32_t partner = 0;        // the other particle of a pair event
  std::uint32_t partner_count = 0;  // its event count when predicted; stale if it has changed
};

class EventQueue {
 public:
  // n particles, each with no event; the heap holds the events at or before `horizon`.
  void reset(std::size_t n, double horizon = std::numeric_limits<double>::infinity());
  // Moves the clock on by `elapsed` (every event time less it) and the horizon to `horizon`.
  void advance_clock(double elapsed, double horizon = std::numeric_limits<double>::infinity());
  void set(std::size_t particle, const Event& event);
  // Bulk filling: place() writes an event without ordering the heap, order() then orders the
  // heap in O(n) (bottom-up); between the two the queue must not be read.
  void place(std::size_t particle, const Event& event) { events_[particle] = event; }
  void order();
  // Whether no event is at or before the horizon.
  bool empty() const { return heap_.empty(); }
  // The particle whose event comes first; only when not empty().
  std::size_t top() const { return heap_.front(); }
  const Event& event(std::size_t particle) const { return events_[particle]; }
  std::size_t size() const { return events_.size(); }

  // The whole state, for checkpoints (the heap's order decides ties, so it is kept as it is).
  template <typename Archive, typename Queue>
  static void transfer(Archive& archive, Queue& queue) {
    archive.values(queue.events_);
    archive.values(queue.heap_);
    archive.values(queue.slot_);
    archive.value(queue.horizon_);
  }

 private:
  bool before(std::size_t a, std::size_t b) const {
    const double ta = events_[a].time;
    const double tb = events_[b].time;
    return ta < tb || (ta == tb && a < b);
  }
  void sift_up(std::size_t slot);
  void sift_down(std::size_t slot);
  void swap_slots(std::size_t a, std::size_t b);
  void remove_slot(std::size_t slot);

  static constexpr std::size_t kOutside = std::numeric_limits<std::size_t>::max();
  std::vector<Event> events_;      // by particle
  std::vector<std::size_t> heap_;  // particles whose event is at or before the horizon, ordered
  std::vector<std::size_t> slot_;  // by particle: its index in heap_, or kOutside
  double horizon_ = std::numeric_limits<double>::infinity();
};

}  // namespace riser
