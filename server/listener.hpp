#pragma once

// Accepts TCP connections on one endpoint and gives each to an HTTP session on its own strand.
// At the connection limit, or out of descriptors, the connection idle the longest is closed to
// make room; with none idle a new connection gets a 503 at the limit, and out of descriptors
// (EMFILE, ENFILE) or memory accepting pauses for a moment instead of spinning.

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/steady_timer.hpp>
#include <memory>

#include "server/session_context.hpp"

namespace riser::server {

class Listener : public std::enable_shared_from_this<Listener> {
 public:
  // Binds and listens; throws boost::system::system_error naming the endpoint's problem.
  Listener(boost::asio::io_context& io, const boost::asio::ip::tcp::endpoint& endpoint,
           SessionContext& context);
  void start();
  void stop();
  unsigned short port() const;

 private:
  void accept();
  void refuse(boost::asio::ip::tcp::socket socket);

  boost::asio::io_context& io_;
  boost::asio::ip::tcp::acceptor acceptor_;
  boost::asio::steady_timer backoff_;
  SessionContext& context_;
};

}  // namespace riser::server
