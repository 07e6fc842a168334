// The indexed-heap event queue (sim/events/event_queue.cpp) against a linear-scan reference on
// seeded random update streams (the typed-test idea of DynamO's event_sorters_test).

#include "sim/events/event_queue.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "sim/core/rng.hpp"

namespace riser {
namespace {

// The obvious queue: scan every entry for the earliest, ties to the lower index.
class ReferenceQueue {
 public:
  void reset(std::size_t n) { events_.assign(n, Event{}); }
  void set(std::size_t particle, const Event& event) { events_[particle] = event; }
  std::size_t top() const {
    std::size_t best = 0;
    for (std::size_t i = 1; i < events_.size(); ++i) {
      if (events_[i].time < events_[best].time) best = i;
    }
    return best;
  }
  const Event& event(std::size_t particle) const { return events_[particle]; }

 private:
  std::vector<Event> events_;
};

// One update of a random stream, the same to the queue and the reference: a random particle
// gets a random whole time below 50 (coarse times make ties, which must resolve to the lower
// index), or one time in ten no event.
void random_update(Rng& rng, std::size_t n, EventQueue& queue, ReferenceQueue& reference) {
  const auto particle = static_cast<std::size_t>(rng.next() % n);
  Event event;
  if (rng.uniform() < 0.9) event.time = static_cast<double>(rng.next() % 50);
  queue.set(particle, event);
  reference.set(particle, event);
}

// Drives the heap and the reference with the same random stream; they must agree at every
// step on which event comes first and when.
TEST(EventQueue, AgreesWithTheReferenceOnRandomUpdates) {
  for (const std::size_t n : {1U, 2U, 7U, 100U, 1000U}) {
    EventQueue queue;
    ReferenceQueue reference;
    queue.reset(n);
    reference.reset(n);
    Rng rng(n, 0);
    for (int k = 0; k < 20000; ++k) {
      random_update(rng, n, queue, reference);
      ASSERT_EQ(queue.event(queue.top()).time, reference.event(reference.top()).time);
      ASSERT_EQ(queue.top(), reference.top()) << "n = " << n << ", update " << k;
    }
  }
}

// With a horizon the heap holds only the events at or before it: on the same random stream the
// first event is the reference's whenever that one is at or before the horizon, and the queue is
// empty otherwise; moving the clock and the horizon on brings later events in.
TEST(EventQueue, AHorizonLeavesLaterEventsOutWithoutChangingWhichComesFirst) {
  for (const std::size_t n : {1U, 2U, 7U, 100U, 1000U}) {
    EventQueue queue;
    ReferenceQueue reference;
    queue.reset(n, 10.0);
    reference.reset(n);
    Rng rng(n, 1);
    for (int k = 0; k < 20000; ++k) {
      random_update(rng, n, queue, reference);
      const double first = reference.event(reference.top()).time;
      ASSERT_EQ(queue.empty(), !(first <= 10.0)) << "n = " << n << ", update " << k;
      if (!queue.empty()) {
        ASSERT_EQ(queue.top(), reference.top()) << "n = " << n << ", update " << k;
      }
    }
    queue.advance_clock(20.0, 10.0);  // the events of 20 to 30 are now due
    std::size_t due = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (queue.event(i).time <= 10.0) ++due;
    std::size_t popped = 0;
    double previous = -std::numeric_limits<double>::infinity();
    while (!queue.empty()) {
      const std::size_t i = queue.top();
      EXPECT_GE(queue.event(i).time, previous);
      previous = queue.event(i).time;
      queue.set(i, Event{});
      ++popped;
    }
    EXPECT_EQ(popped, due) << "n = " << n;
  }
}

TEST(EventQueue, PoppingInOrderGivesSortedTimes) {
  EventQueue queue;
  const std::size_t n = 500;
  queue.reset(n);
  Rng rng(9, 0);
  for (std::size_t i = 0; i < n; ++i)
    queue.set(i, Event{.time = rng.uniform()});
  double previous = -1.0;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = queue.top();
    EXPECT_GE(queue.event(i).time, previous);
    previous = queue.event(i).time;
    queue.set(i, Event{});  // retire it
  }
  EXPECT_EQ(queue.event(queue.top()).time, std::numeric_limits<double>::infinity());
}

// Advancing the clock keeps every event, each earlier by exactly the elapsed time where that is
// representable, in (time, particle) order.
TEST(EventQueue, AdvancingTheClockKeepsEveryEventInOrder) {
  EventQueue queue;
  const std::size_t n = 300;
  queue.reset(n);
  Rng rng(11, 0);
  std::vector<double> times(n);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    times[i] = 1.0 + rng.uniform();  // in [1, 2): each minus 1 is exact
    queue.set(i, Event{.time = times[i]});
  }
  times[n - 1] = std::numeric_limits<double>::infinity();  // none: stays none
  queue.advance_clock(1.0);
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&times](std::size_t a, std::size_t b) { return times[a] < times[b]; });
  order.pop_back();  // the event-less particle, last
  for (const std::size_t expected : order) {
    const std::size_t i = queue.top();
    ASSERT_EQ(i, expected);
    EXPECT_EQ(queue.event(i).time, times[i] - 1.0);
    queue.set(i, Event{});
  }
  EXPECT_EQ(queue.event(n - 1).time, std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace riser
