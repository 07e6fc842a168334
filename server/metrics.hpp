#pragma once

// Counters of the daemon for GET /metrics (Prometheus text): requests by status, WebSocket
// viewers and frames sent and dropped. Written from any thread.

#include <array>
#include <atomic>
#include <cstdint>

namespace riser::server {

struct Metrics {
  std::array<std::atomic<std::uint64_t>, 600> responses_by_status{};
  std::atomic<std::uint64_t> frames_sent{0};
  std::atomic<std::uint64_t> frames_dropped{0};  // a newer frame replaced one a viewer had not sent
  std::atomic<std::uint64_t> control_messages_sent{0};
  std::atomic<std::int64_t> viewers{0};
  std::atomic<std::uint64_t> viewers_refused{0};  // beyond the limit per run
};

}  // namespace riser::server
