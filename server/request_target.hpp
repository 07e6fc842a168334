#pragma once

// The request target of an HTTP request line, split into its percent-decoded path and query
// parameters (RFC 3986; '+' in a query means a space, as HTML forms send it).

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace riser::server {

struct RequestTarget {
  std::string path;
  std::map<std::string, std::string> query;
};

// Nothing when the target is not in origin form ("/..."), or holds a malformed escape or an
// escaped NUL.
std::optional<RequestTarget> parse_target(std::string_view target);

// The parts of a separated list ("a,b" -> a, b; "" -> one empty part), e.g. of a query value.
std::vector<std::string> split_list(std::string_view text, char separator);

}  // namespace riser::server
