#pragma once

// What every connection of the daemon shares: the handlers and the threads they run on, the run
// manager, the counters and the limits on requests and viewers.

#include <boost/asio/thread_pool.hpp>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>

#include "server/api.hpp"
#include "server/metrics.hpp"
#include "server/run_manager.hpp"

namespace riser::server {

// Connections waiting on their clients, oldest first: idle between requests, or sending a
// request's headers or body slowly. They are what the daemon closes to make room when it holds
// as many connections as it may, or has no descriptor left, so that a fresh request is still
// answered; a connection whose request is being handled or answered is never among them.
class IdleConnections {
 public:
  using Id = std::uint64_t;
  // `close` closes the connection (from any thread: it posts onto the connection's strand).
  Id add(std::function<void()> close) {
    const std::lock_guard lock(mutex_);
    idle_.emplace(next_, std::move(close));
    return next_++;
  }
  void remove(Id id) {
    const std::lock_guard lock(mutex_);
    idle_.erase(id);
  }
  // Closes the connection idle the longest; false when none is.
  bool close_oldest() {
    std::function<void()> close;
    {
      const std::lock_guard lock(mutex_);
      if (idle_.empty()) return false;
      close = std::move(idle_.begin()->second);
      idle_.erase(idle_.begin());
    }
    close();
    return true;
  }

 private:
  std::mutex mutex_;
  std::map<Id, std::function<void()>> idle_;  // the id is the order of arrival
  Id next_ = 1;
};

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
  // Beyond, the connection idle the longest is closed for a new one, or the new one gets a 503
  // when none is idle.
  std::size_t max_connections = 1024;
  IdleConnections idle{};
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
