#pragma once

// The latest frame of one run, shared by its viewers (ARCHITECTURE.md, The daemon). The simulation
// thread asks `due` after each step and publishes a frame only when some viewer wants one that
// soon; it never waits for a viewer. Each viewer reads the latest frame at its own rate, and a
// frame is encoded once per distinct request and shared by every viewer that asks for the same.
// Beside the frame, the run manager publishes the run's status as viewers are told of it (its
// state at each change, the series once named), so that a viewer never takes the manager's lock.

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "server/run_record.hpp"
#include "sim/run/frame.hpp"

namespace riser::server {

class FrameSlot {
 public:
  using Clock = std::chrono::steady_clock;

  explicit FrameSlot(int max_viewers) : max_viewers_(max_viewers) {}

  // Simulation side: true when a viewer is attached and its interval has passed.
  bool due(Clock::time_point now);
  // Numbers the frame and makes it the latest; replaces the previous one.
  void publish(Frame frame);

  // Viewers that bear the daemon's token have slots of their own, beyond the limit: sixteen
  // anonymous viewers cannot lock the run's owner out.
  static constexpr int kTokenHolderSlots = 4;

  // Viewer side. A viewer asks for frames at `rate_hz`; attach refuses beyond the viewer limit,
  // or for a token holder beyond kTokenHolderSlots of them.
  std::optional<std::uint64_t> attach(double rate_hz, bool token_holder = false);
  void set_rate(std::uint64_t viewer, double rate_hz);
  void detach(std::uint64_t viewer);
  int viewers() const;

  // The latest frame's sequence number, 0 before the first.
  std::uint64_t latest_sequence() const;
  // The latest frame encoded for `request`: once per frame and request (two viewers asking at
  // the same instant may both encode; one result is kept).
  std::shared_ptr<const std::string> encoded(const FrameRequest& request);
  std::shared_ptr<const Frame> latest() const;
  // Encodings made, for tests.
  std::uint64_t encodings() const;

  // Run manager side: the run's record at a change of state, without its case; the series'
  // names and latest values when its first record is made; that the run was deleted.
  void publish_status(RunRecord status);
  void publish_series(std::vector<SeriesValue> latest,
                      std::shared_ptr<const std::vector<SeriesMatrixInfo>> matrices);
  void publish_removed();
  // Viewer side: the status last published, with the series once named; null before the first
  // and once the run is deleted.
  std::shared_ptr<const RunRecord> status() const;

 private:
  mutable std::mutex mutex_;
  int max_viewers_;
  std::map<std::uint64_t, double> rates_;  // viewer -> frames per second
  std::set<std::uint64_t> token_holders_;  // the viewers of rates_ that bore the token
  std::uint64_t next_viewer_ = 1;
  Clock::time_point last_published_{};
  std::shared_ptr<const Frame> latest_;
  std::map<std::string, std::shared_ptr<const std::string>> encoded_;  // for latest_
  std::uint64_t encodings_ = 0;
  std::shared_ptr<const RunRecord> status_;
};

}  // namespace riser::server
