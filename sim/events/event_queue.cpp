#include "sim/events/event_queue.hpp"

#include <utility>

namespace riser {

void EventQueue::reset(std::size_t n, double horizon) {
  events_.assign(n, Event{});
  horizon_ = horizon;
  order();
}

void EventQueue::advance_clock(double elapsed, double horizon) {
  for (Event& event : events_)
    event.time -= elapsed;
  horizon_ = horizon;
  // The heap is made again, in O(n): the horizon has moved, and so no rounding of the times can
  // leave it out of (time, particle) order.
  order();
}

void EventQueue::order() {
  heap_.clear();
  slot_.resize(events_.size());
  for (std::size_t particle = 0; particle < events_.size(); ++particle) {
    if (events_[particle].time <= horizon_) {
      slot_[particle] = heap_.size();
      heap_.push_back(particle);
    } else {
      slot_[particle] = kOutside;
    }
  }
  for (std::size_t slot = heap_.size() / 2; slot-- > 0;)
    sift_down(slot);
}

void EventQueue::set(std::size_t particle, const Event& event) {
  const double old_time = events_[particle].time;
  events_[particle] = event;
  const bool due = event.time <= horizon_;
  const std::size_t slot = slot_[particle];
  if (slot == kOutside) {
    if (!due) return;
    slot_[particle] = heap_.size();
    heap_.push_back(particle);
    sift_up(heap_.size() - 1);
  } else if (!due) {
    remove_slot(slot);
  } else if (event.time < old_time) {
    sift_up(slot);
  } else {
    sift_down(slot);
  }
}

// Takes the particle at `slot` out of the heap: the last one moves into its place and is sifted
// the way its time says.
void EventQueue::remove_slot(std::size_t slot) {
  slot_[heap_[slot]] = kOutside;
  const std::size_t last = heap_.back();
  heap_.pop_back();
  if (slot == heap_.size()) return;
  heap_[slot] = last;
  slot_[last] = slot;
  sift_up(slot);
  sift_down(slot_[last]);
}

void EventQueue::swap_slots(std::size_t a, std::size_t b) {
  std::swap(heap_[a], heap_[b]);
  slot_[heap_[a]] = a;
  slot_[heap_[b]] = b;
}

void EventQueue::sift_up(std::size_t slot) {
  while (slot > 0) {
    const std::size_t parent = (slot - 1) / 2;
    if (!before(heap_[slot], heap_[parent])) break;
    swap_slots(slot, parent);
    slot = parent;
  }
}

void EventQueue::sift_down(std::size_t slot) {
  for (;;) {
    const std::size_t left = 2 * slot + 1;
    if (left >= heap_.size()) break;
    const std::size_t right = left + 1;
    std::size_t child = left;
    if (right < heap_.size() && before(heap_[right], heap_[left])) child = right;
    if (!before(heap_[child], heap_[slot])) break;
    swap_slots(slot, child);
    slot = child;
  }
}

}  // namespace riser
