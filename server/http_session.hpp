#pragma once

// One HTTP connection (Beast): reads a request within the body and header limits, answers it
// through the transport-free Api, keeps the connection alive between requests, and hands a
// WebSocket upgrade of /api/v1/runs/{id}/stream to a StreamSession. One request at a time per
// connection, so the queue per connection is bounded by construction.

#include <boost/asio/ip/tcp.hpp>

#include "server/session_context.hpp"

namespace riser::server {

// Starts serving the socket; the session owns itself until the connection closes.
void serve_http(boost::asio::ip::tcp::socket socket, SessionContext& context);

}  // namespace riser::server
