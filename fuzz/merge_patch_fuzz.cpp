// The merge patch of the daemon's submissions: any bytes as the overrides of the reference
// preset. It either refuses them with std::invalid_argument or gives JSON that the case reader
// takes (with or without errors) without throwing.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <string_view>

#include "sim/case/case_json.hpp"
#include "sim/case/presets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view patch(reinterpret_cast<const char*>(data), size);
  const riser::Preset* preset = riser::find_preset("inelastic");
  if (preset == nullptr) std::abort();
  std::string merged;
  try {
    merged = riser::merge_patch(preset->json, patch);
  } catch (const std::invalid_argument&) {
    return 0;
  }
  const riser::CaseParseResult parsed = riser::parse_case(merged);
  if (!parsed.ok() && parsed.errors.empty()) std::abort();
  return 0;
}
