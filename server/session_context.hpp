#pragma once

// What every connection of the daemon shares: the handlers and the threads they run on, the run
// manager, the counters and the limits on requests and viewers.

#include <boost/asio/thread_pool.hpp>
#include <chrono>
#include <cstddef>

#include "server/api.hpp"
#include "server/metrics.hpp"
#include "server/run_manager.hpp"

namespace riser::server {

struct SessionContext {
  Api& api;
  // The API's handlers run here, not on the I/O threads: a handler that waits for the disk (the
  // registry's fsync, a large series) then holds up no other connection.
  boost::asio::thread_pool& handler_threads;
  RunManager& runs;
  Metrics& metrics;
  std::size_t body_limit = 1 << 20;
  std::size_t header_limit = 16 << 10;
  std::chrono::seconds request_timeout{30};
  std::chrono::seconds viewer_timeout{30};  // a viewer that answers no ping for this long is closed
  std::size_t max_connections = 1024;       // beyond, a new connection gets a 503 and is closed
};

// Counts one open connection in Metrics::connections for as long as it lives.
class ConnectionCount {
 public:
  explicit ConnectionCount(Metrics& metrics) : metrics_(metrics) { ++metrics_.connections; }
  ~ConnectionCount() { --metrics_.connections; }
  ConnectionCount(const ConnectionCount&) = delete;
  ConnectionCount& operator=(const ConnectionCount&) = delete;

 private:
  Metrics& metrics_;
};

}  // namespace riser::server
