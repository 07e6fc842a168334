#include "server/request_origin.hpp"

#include <arpa/inet.h>

#include <algorithm>

#include "server/problem.hpp"
#include "server/request_target.hpp"

namespace riser::server {
namespace {

bool is_ipv4(const std::string& text) {
  in_addr address{};
  return inet_pton(AF_INET, text.c_str(), &address) == 1;
}

bool is_ipv6(const std::string& text) {
  in6_addr address{};
  return inet_pton(AF_INET6, text.c_str(), &address) == 1;
}

bool is_port(std::string_view text) {
  return !text.empty() && text.size() <= 5 &&
         std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// The host of a Host header without its port, in lower case; none when it is malformed.
std::optional<std::string> host_name(std::string_view host) {
  host = trim_whitespace(host);
  if (host.starts_with('[')) {
    const std::size_t close = host.find(']');
    if (close == std::string_view::npos) return std::nullopt;
    const std::string_view rest = host.substr(close + 1);
    if (!rest.empty() && !(rest.starts_with(':') && is_port(rest.substr(1)))) return std::nullopt;
    return lower_case(host.substr(0, close + 1));
  }
  const std::size_t colon = host.rfind(':');
  if (colon != std::string_view::npos) {
    if (!is_port(host.substr(colon + 1))) return std::nullopt;
    host = host.substr(0, colon);
  }
  if (host.empty()) return std::nullopt;
  return lower_case(host);
}

bool is_json_type(std::string_view content_type) {
  const std::string type = media_type(content_type);
  return type == "application/json" ||
         (type.starts_with("application/") && type.ends_with("+json"));
}

}  // namespace

bool is_mutating(std::string_view method) {
  return method != "GET" && method != "HEAD" && method != "OPTIONS";
}

bool is_allowed_host(std::string_view host, const std::vector<std::string>& allowed_names) {
  const std::optional<std::string> name = host_name(host);
  if (!name) return false;
  if (name->starts_with('[')) return is_ipv6(name->substr(1, name->size() - 2));
  if (is_ipv4(*name) || *name == "localhost" || name->ends_with(".localhost")) return true;
  return std::any_of(allowed_names.begin(), allowed_names.end(),
                     [&](const std::string& allowed) { return lower_case(allowed) == *name; });
}

std::optional<Response> cross_site_problem(const Request& request, bool websocket_handshake,
                                           const std::vector<std::string>& allowed_names) {
  // A request without Host (HTTP/1.0) is not a browser's, which always sends one.
  const std::string host = request.header("host").value_or("");
  if (request.header("host") && !is_allowed_host(host, allowed_names)) {
    return problem(
        403, "host-not-allowed", "Host not allowed",
        "riserd answers requests for its IP addresses and localhost, and for the names "
        "given with --allow-host; a request for another name may come from a page "
        "that rebinds its DNS name to this machine",
        {{FieldProblem::Where::header, "host",
          "expected an IP address, localhost or an --allow-host name, got \"" + host + "\""}});
  }
  const bool changes = is_mutating(request.method);
  if (!changes && !websocket_handshake) return std::nullopt;
  const std::optional<std::string> origin = request.header("origin");
  const std::string own_host = lower_case(trim_whitespace(host));
  const std::string own_origin_http = "http://" + own_host;
  const std::string seen = origin ? lower_case(trim_whitespace(*origin)) : "";
  const bool foreign_origin = origin && seen != own_origin_http && seen != "https://" + own_host;
  if (foreign_origin || lower_case(request.header("sec-fetch-site").value_or("")) == "cross-site") {
    return problem(
        403, "cross-origin-request", "Cross-origin request refused",
        std::string(websocket_handshake ? "a stream" : "a request that changes something") +
            " is taken only from riserd's own pages or from clients that are not browsers",
        {{FieldProblem::Where::header, origin ? "origin" : "sec-fetch-site",
          "expected " + own_origin_http + " or no Origin, got \"" +
              (origin ? *origin : "cross-site") + "\""}});
  }
  if (!changes) return std::nullopt;
  const std::optional<std::string> type = request.header("content-type");
  if ((type && !is_json_type(*type)) || (!type && !request.body.empty())) {
    return problem(415, "unsupported-media-type", "Unsupported media type",
                   "request bodies are JSON (application/json)",
                   {{FieldProblem::Where::header, "content-type",
                     "expected application/json, got \"" + type.value_or("") + "\""}});
  }
  return std::nullopt;
}

}  // namespace riser::server
