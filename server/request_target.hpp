#pragma once

// The request target of an HTTP request line, split into its percent-decoded path and query
// parameters (RFC 3986; '+' in a query means a space, as HTML forms send it).

#include <map>
#include <optional>
#include <string>
#include <string_view>

namespace riser::server {

struct RequestTarget {
  std::string path;
  std::map<std::string, std::string> query;
};

// Nothing when the target is not in origin form ("/..."), or holds a malformed escape or an
// escaped NUL.
std::optional<RequestTarget> parse_target(std::string_view target);

}  // namespace riser::server
