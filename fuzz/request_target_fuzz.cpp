// The request-target decoder on any bytes: what it accepts decodes to UTF-8 without NUL in
// every part (so it can reach a JSON document), and what it refuses it says why.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "server/request_target.hpp"

namespace {
bool clean(const std::string& text) {
  return riser::server::is_utf8(text) && text.find('\0') == std::string::npos;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view target(reinterpret_cast<const char*>(data), size);
  std::string why;
  const auto parsed = riser::server::parse_target(target, &why);
  if (!parsed) {
    if (why.empty()) std::abort();
    return 0;
  }
  if (!clean(parsed->path)) std::abort();
  for (const auto& [name, value] : parsed->query) {
    if (!clean(name) || !clean(value)) std::abort();
  }
  return 0;
}
