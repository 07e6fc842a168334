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

// Nothing when the target is not in origin form ("/..."), or holds a malformed escape, an escaped
// NUL, or bytes that do not decode to UTF-8 (every decoded string may reach a JSON document);
// then `why`, if given, says which part and how, for the 400.
std::optional<RequestTarget> parse_target(std::string_view target, std::string* why = nullptr);

// Whether text is well-formed UTF-8 (RFC 3629: no overlong forms, surrogates or code points
// beyond U+10FFFF).
bool is_utf8(std::string_view text);

// The parts of a separated list ("a,b" -> a, b; "" -> one empty part), e.g. of a query value.
std::vector<std::string> split_list(std::string_view text, char separator);

// Text without the spaces and tabs around it (HTTP's optional whitespace, RFC 9110 section 5.6.3).
std::string_view trim_whitespace(std::string_view text);

// ASCII letters in lower case, for the case-insensitive parts of HTTP (field names, codings,
// media types).
std::string lower_case(std::string_view text);

// The media type of a Content-Type value without its parameters, in lower case
// ("Application/JSON; charset=utf-8" -> "application/json"), RFC 9110 section 8.3.1.
std::string media_type(std::string_view content_type);

}  // namespace riser::server
