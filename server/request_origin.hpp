#pragma once

// Which requests a browser could have been made to send by a page that is not riserd's own, and
// so are refused: the defences a local HTTP service needs against DNS rebinding and cross-site
// request forgery (the Host, Origin and Sec-Fetch-Site checks of the OWASP CSRF prevention
// cheat sheet). Pure functions of the request's headers; the API and the WebSocket upgrade ask
// them before anything else.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "server/http_message.hpp"

namespace riser::server {

// Whether a request of this method changes something: any but GET, HEAD and OPTIONS.
bool is_mutating(std::string_view method);

// A Host header riserd answers: an IP address literal (v4, or v6 in brackets), "localhost" or a
// name under it, or one of `allowed_names` (riserd --allow-host), with or without a port; names
// compare without regard to case. A DNS name that is not allowed is what rebinding uses.
bool is_allowed_host(std::string_view host, const std::vector<std::string>& allowed_names);

// Why the request must be refused, as a problem to answer with; none when it may go on.
// - Every request: a Host that is_allowed_host refuses (403 host-not-allowed); a request with
//   no Host at all (HTTP/1.0) is not a browser's and passes.
// - A request that changes something (any method but GET, HEAD and OPTIONS) and a WebSocket
//   handshake (which a page may open to any origin): an Origin other than riserd's own, that is
//   "http://" or "https://" and the request's Host, or "null", or Sec-Fetch-Site cross-site
//   (403 cross-origin-request). A client that is not a browser sends no Origin and passes.
// - A request that changes something and carries a body or a Content-Type other than JSON
//   (application/json or application/*+json): 415 unsupported-media-type, since a form or
//   text/plain body is what a page can send across origins without asking.
std::optional<Response> cross_site_problem(const Request& request, bool websocket_handshake,
                                           const std::vector<std::string>& allowed_names);

}  // namespace riser::server
