// The case reader on any bytes: it reports errors and never throws, and a case it accepts
// writes out as JSON that reads back to the same case.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "sim/case/case_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const riser::CaseParseResult parsed = riser::parse_case(text);
  if (!parsed.ok()) {
    if (parsed.errors.empty()) std::abort();  // refused without a reason
    return 0;
  }
  const std::string written = riser::write_case_json(*parsed.value);
  const riser::CaseParseResult again = riser::parse_case(written);
  if (!again.ok() || riser::write_case_json(*again.value) != written) std::abort();
  return 0;
}
