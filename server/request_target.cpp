#include "server/request_target.hpp"

#include <cctype>
#include <cstdint>

namespace riser::server {
namespace {

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

enum class DecodeError { none, malformed_escape, nul, not_utf8 };

std::optional<std::string> decode(std::string_view text, bool plus_is_space, DecodeError& error) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t k = 0; k < text.size(); ++k) {
    const char c = text[k];
    if (c == '%') {
      const int high = k + 2 < text.size() ? hex_value(text[k + 1]) : -1;
      const int low = k + 2 < text.size() ? hex_value(text[k + 2]) : -1;
      if (high < 0 || low < 0) {
        error = DecodeError::malformed_escape;
        return std::nullopt;
      }
      const char decoded = static_cast<char>(high * 16 + low);
      if (decoded == '\0') {
        error = DecodeError::nul;
        return std::nullopt;
      }
      out.push_back(decoded);
      k += 2;
    } else if (c == '\0') {
      error = DecodeError::nul;
      return std::nullopt;
    } else if (c == '+' && plus_is_space) {
      out.push_back(' ');
    } else {
      out.push_back(c);
    }
  }
  if (!is_utf8(out)) {
    error = DecodeError::not_utf8;
    return std::nullopt;
  }
  return out;
}

std::string describe(DecodeError error, const std::string& part) {
  switch (error) {
    case DecodeError::malformed_escape:
      return part + " holds a malformed percent escape (expected %XX with hexadecimal digits)";
    case DecodeError::nul:
      return part + " holds a NUL (%00)";
    case DecodeError::not_utf8:
      return part + " does not decode to UTF-8";
    case DecodeError::none:
      break;
  }
  return part + " is not valid";
}

}  // namespace

bool is_utf8(std::string_view text) {
  std::size_t k = 0;
  while (k < text.size()) {
    const auto byte = static_cast<unsigned char>(text[k]);
    if (byte < 0x80) {
      ++k;
      continue;
    }
    std::size_t length = 0;
    std::uint32_t code = 0;
    std::uint32_t smallest = 0;
    if ((byte & 0xE0) == 0xC0) {
      length = 2, code = byte & 0x1Fu, smallest = 0x80;
    } else if ((byte & 0xF0) == 0xE0) {
      length = 3, code = byte & 0x0Fu, smallest = 0x800;
    } else if ((byte & 0xF8) == 0xF0) {
      length = 4, code = byte & 0x07u, smallest = 0x10000;
    } else {
      return false;
    }
    if (k + length > text.size()) return false;
    for (std::size_t m = 1; m < length; ++m) {
      const auto next = static_cast<unsigned char>(text[k + m]);
      if ((next & 0xC0) != 0x80) return false;
      code = (code << 6) | (next & 0x3Fu);
    }
    if (code < smallest || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return false;
    k += length;
  }
  return true;
}

std::optional<RequestTarget> parse_target(std::string_view target, std::string* why) {
  const auto refuse = [why](DecodeError error, const std::string& part) {
    if (why) *why = describe(error, part);
    return std::nullopt;
  };
  if (!target.starts_with('/')) {
    if (why) *why = "the request target is not an origin-form path (\"/...\")";
    return std::nullopt;
  }
  RequestTarget result;
  const std::size_t question = target.find('?');
  DecodeError error = DecodeError::none;
  std::optional<std::string> path = decode(target.substr(0, question), false, error);
  if (!path) return refuse(error, "the path");
  result.path = std::move(*path);
  if (question == std::string_view::npos) return result;
  std::string_view rest = target.substr(question + 1);
  while (!rest.empty()) {
    const std::size_t amp = rest.find('&');
    const std::string_view pair = rest.substr(0, amp);
    rest = amp == std::string_view::npos ? std::string_view() : rest.substr(amp + 1);
    if (pair.empty()) continue;
    const std::size_t equals = pair.find('=');
    std::optional<std::string> name = decode(pair.substr(0, equals), true, error);
    if (!name) return refuse(error, "a query parameter's name");
    std::optional<std::string> value = equals == std::string_view::npos
                                           ? std::string()
                                           : decode(pair.substr(equals + 1), true, error);
    if (!value) return refuse(error, "query parameter \"" + *name + "\"");
    result.query[std::move(*name)] = std::move(*value);
  }
  return result;
}

std::string_view trim_whitespace(std::string_view text) {
  const std::size_t first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  return text.substr(first, text.find_last_not_of(" \t") - first + 1);
}

std::string lower_case(std::string_view text) {
  std::string out(text);
  for (char& c : out)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string media_type(std::string_view content_type) {
  return lower_case(trim_whitespace(content_type.substr(0, content_type.find(';'))));
}

std::vector<std::string> split_list(std::string_view text, char separator) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = text.find(separator, start);
    parts.emplace_back(text.substr(start, end - start));
    if (end == std::string_view::npos) return parts;
    start = end + 1;
  }
}

}  // namespace riser::server
