#include "server/frame_slot.hpp"

#include <algorithm>

namespace riser::server {

bool FrameSlot::due(Clock::time_point now) {
  const std::lock_guard lock(mutex_);
  if (rates_.empty()) return false;
  double fastest = 0.0;
  for (const auto& [viewer, rate] : rates_)
    fastest = std::max(fastest, rate);
  return now - last_published_ >= std::chrono::duration<double>(1.0 / fastest);
}

void FrameSlot::publish(Frame frame) {
  const std::lock_guard lock(mutex_);
  frame.sequence = (latest_ ? latest_->sequence : 0) + 1;
  latest_ = std::make_shared<const Frame>(std::move(frame));
  encoded_.clear();
  last_published_ = Clock::now();
}

std::optional<std::uint64_t> FrameSlot::attach(double rate_hz, bool token_holder) {
  const std::lock_guard lock(mutex_);
  const auto holders = static_cast<int>(token_holders_.size());
  if (token_holder ? holders >= kTokenHolderSlots
                   : static_cast<int>(rates_.size()) - holders >= max_viewers_)
    return std::nullopt;
  const std::uint64_t viewer = next_viewer_++;
  rates_[viewer] = rate_hz;
  if (token_holder) token_holders_.insert(viewer);
  return viewer;
}

void FrameSlot::set_rate(std::uint64_t viewer, double rate_hz) {
  const std::lock_guard lock(mutex_);
  if (const auto found = rates_.find(viewer); found != rates_.end()) found->second = rate_hz;
}

void FrameSlot::detach(std::uint64_t viewer) {
  const std::lock_guard lock(mutex_);
  rates_.erase(viewer);
  token_holders_.erase(viewer);
}

int FrameSlot::viewers() const {
  const std::lock_guard lock(mutex_);
  return static_cast<int>(rates_.size());
}

std::uint64_t FrameSlot::latest_sequence() const {
  const std::lock_guard lock(mutex_);
  return latest_ ? latest_->sequence : 0;
}

std::shared_ptr<const std::string> FrameSlot::encoded(const FrameRequest& request) {
  std::shared_ptr<const Frame> frame;
  const std::string key = request.key();
  {
    const std::lock_guard lock(mutex_);
    if (!latest_) return nullptr;
    if (const auto found = encoded_.find(key); found != encoded_.end()) return found->second;
    frame = latest_;
  }
  // Encoded outside the lock, so that the simulation's publish never waits for it.
  auto bytes = std::make_shared<const std::string>(encode_frame(*frame, request));
  const std::lock_guard lock(mutex_);
  ++encodings_;
  if (latest_ == frame) encoded_.emplace(key, bytes);
  return bytes;
}

std::shared_ptr<const Frame> FrameSlot::latest() const {
  const std::lock_guard lock(mutex_);
  return latest_;
}

std::uint64_t FrameSlot::encodings() const {
  const std::lock_guard lock(mutex_);
  return encodings_;
}

void FrameSlot::publish_status(RunRecord status) {
  status.case_json.clear();
  const std::lock_guard lock(mutex_);
  // A record made before the series were named keeps those published since.
  if (status_ && status.latest.empty()) {
    status.latest = status_->latest;
    status.matrices = status_->matrices;
  }
  status_ = std::make_shared<const RunRecord>(std::move(status));
}

void FrameSlot::publish_series(std::vector<SeriesValue> latest,
                               std::shared_ptr<const std::vector<SeriesMatrixInfo>> matrices) {
  const std::lock_guard lock(mutex_);
  auto status = std::make_shared<RunRecord>(status_ ? *status_ : RunRecord{});
  status->latest = std::move(latest);
  status->matrices = std::move(matrices);
  status_ = std::move(status);
}

void FrameSlot::publish_removed() {
  const std::lock_guard lock(mutex_);
  status_.reset();
}

std::shared_ptr<const RunRecord> FrameSlot::status() const {
  const std::lock_guard lock(mutex_);
  return status_;
}

}  // namespace riser::server
