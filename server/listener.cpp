#include "server/listener.hpp"

#include <boost/asio/strand.hpp>
#include <boost/system/system_error.hpp>
#include <cstdio>

#include "server/http_session.hpp"

namespace riser::server {

namespace net = boost::asio;
using tcp = net::ip::tcp;

Listener::Listener(net::io_context& io, const tcp::endpoint& endpoint, SessionContext& context)
    : io_(io), acceptor_(net::make_strand(io)), context_(context) {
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
        if (!error) serve_http(std::move(socket), self->context_);
        self->accept();
      });
}

}  // namespace riser::server
