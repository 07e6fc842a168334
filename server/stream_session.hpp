#pragma once

// One viewer of a run over WebSocket (docs/design.md section 3.3): a JSON hello, then binary frames
// at the rate the viewer asks for, from the run's FrameSlot. One write in flight; only the latest
// frame is ever pending, so a slow viewer skips frames (counted as dropped) and the simulation
// never waits for it; JSON control messages queue and are never dropped. Pings keep the
// connection alive, and a viewer that does not answer within the idle timeout is closed.

#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/http/message.hpp>
#include <boost/beast/http/string_body.hpp>
#include <memory>
#include <optional>
#include <string>

#include "server/frame_slot.hpp"
#include "server/session_context.hpp"

namespace riser::server {

// Accepts the upgrade and streams run `id` to the viewer registered in `slot` as `viewer`: the
// hello from `run` (the run as the handler threads found it, none if it was gone), then frames
// and the status the run manager publishes in the slot. Nothing here takes the manager's lock
// or reads a file.
void serve_stream(boost::asio::ip::tcp::socket socket,
                  boost::beast::http::request<boost::beast::http::string_body> upgrade,
                  SessionContext& context, std::string id, std::shared_ptr<FrameSlot> slot,
                  std::uint64_t viewer, std::optional<RunRecord> run);

}  // namespace riser::server
