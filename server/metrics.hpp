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
  std::atomic<std::uint64_t> viewers_refused{0};              // beyond the limit per run
  std::atomic<std::uint64_t> internal_errors{0};              // handlers that threw
  std::atomic<std::uint64_t> connections_refused{0};          // beyond the connection limit
  std::atomic<std::uint64_t> idle_connections_closed{0};      // to make room for a new one
  std::atomic<std::int64_t> connections{0};                   // open HTTP and WebSocket connections
  std::atomic<std::uint64_t> viewers_closed_for_flooding{0};  // control queue overrun (1008)
};

}  // namespace riser::server
