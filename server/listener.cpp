#include "server/listener.hpp"

#include <boost/asio/strand.hpp>
#include <boost/system/system_error.hpp>
#include <chrono>
#include <cstdio>
#include <string_view>

#include "server/http_session.hpp"

namespace riser::server {

namespace net = boost::asio;
using tcp = net::ip::tcp;

namespace {
// How long accepting pauses when the process has no descriptor or memory for a connection.
constexpr std::chrono::milliseconds kBackoff{100};
// How long it waits after closing an idle connection for the descriptor to come free.
constexpr std::chrono::milliseconds kRetryAfterClosing{5};
}  // namespace

Listener::Listener(net::io_context& io, const tcp::endpoint& endpoint, SessionContext& context)
    : io_(io),
      acceptor_(net::make_strand(io)),
      backoff_(acceptor_.get_executor()),
      context_(context) {
  acceptor_.open(endpoint.protocol());
  acceptor_.set_option(net::socket_base::reuse_address(true));
  acceptor_.bind(endpoint);
  acceptor_.listen(net::socket_base::max_listen_connections);
}

void Listener::start() {
  accept();
}

void Listener::stop() {
  net::post(acceptor_.get_executor(), [self = shared_from_this()] {
    boost::system::error_code ignored;
    self->acceptor_.close(ignored);
    self->backoff_.cancel();
  });
}

unsigned short Listener::port() const {
  return acceptor_.local_endpoint().port();
}

void Listener::accept() {
  acceptor_.async_accept(
      net::make_strand(io_),
      [self = shared_from_this()](boost::system::error_code error, tcp::socket socket) {
        if (error == net::error::operation_aborted || !self->acceptor_.is_open()) return;
        if (error == net::error::no_descriptors || error == net::error::no_buffer_space ||
            error == net::error::no_memory ||
            error == boost::system::errc::too_many_files_open_in_system) {
          // The pending connection stays in the backlog until a descriptor is free: closing an
          // idle connection frees one at once, else accepting waits.
          const bool freed = self->context_.idle.close_oldest();
          if (freed) ++self->context_.metrics.idle_connections_closed;
          self->backoff_.expires_after(freed ? kRetryAfterClosing : kBackoff);
          self->backoff_.async_wait([self](boost::system::error_code wait_error) {
            if (!wait_error && self->acceptor_.is_open()) self->accept();
          });
          return;
        }
        if (!error) {
          const bool full = static_cast<std::size_t>(self->context_.metrics.connections.load()) >=
                            self->context_.max_connections;
          if (!full) {
            serve_http(std::move(socket), self->context_);
          } else if (self->context_.idle.close_oldest()) {
            ++self->context_.metrics.idle_connections_closed;
            serve_http(std::move(socket), self->context_);
          } else {
            self->refuse(std::move(socket));
          }
        }
        self->accept();
      });
}

void Listener::refuse(tcp::socket socket) {
  ++context_.metrics.connections_refused;
  static constexpr std::string_view kBusy =
      "HTTP/1.1 503 Service Unavailable\r\nContent-Type: application/problem+json\r\n"
      "Retry-After: 5\r\nConnection: close\r\nContent-Length: 146\r\n\r\n"
      "{\"type\":\"/problems/too-many-connections\",\"title\":\"Too many connections\","
      "\"status\":503,\"detail\":\"the daemon holds as many connections as it allows\"}";
  // One try without blocking: a client that cannot take 300 bytes at once gets only the close.
  boost::system::error_code ignored;
  socket.non_blocking(true, ignored);
  socket.write_some(net::buffer(kBusy.data(), kBusy.size()), ignored);
  socket.shutdown(tcp::socket::shutdown_both, ignored);
  socket.close(ignored);
}

}  // namespace riser::server
