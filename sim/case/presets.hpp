#pragma once

// The preset cases of configs/, compiled into the library (cmake/EmbedPresets.cmake).

#include <span>
#include <string>
#include <string_view>

namespace riser {

struct Preset {
  std::string_view name;   // file stem, unique over all groups
  std::string_view group;  // "paper" (cases of the paper) or "verify" (verification scenes)
  std::string_view path;   // relative to the source tree
  std::string_view json;
};

std::span<const Preset> presets();
const Preset* find_preset(std::string_view name);
// Every preset's name, comma-separated: what an error says is allowed.
std::string preset_names();

}  // namespace riser
