#pragma once

// The text of a JSON document as riserd sends it. Bytes that are not UTF-8 become U+FFFD
// instead of an exception: a path or a header that reaches a response can never make the dump
// throw (request targets are checked before that; this is the second line).

#include <nlohmann/json.hpp>
#include <string>

namespace riser::server {

template <typename Json>
std::string json_text(const Json& document, int indent = -1) {
  return document.dump(indent, ' ', false, Json::error_handler_t::replace);
}

}  // namespace riser::server
