#include "sim/case/presets.hpp"

#include <algorithm>

namespace riser {

const Preset* find_preset(std::string_view name) {
  const auto all = presets();
  const auto found =
      std::find_if(all.begin(), all.end(), [name](const Preset& p) { return p.name == name; });
  return found == all.end() ? nullptr : &*found;
}

std::string preset_names() {
  std::string names;
  for (const Preset& p : presets())
    names += (names.empty() ? "" : ", ") + std::string(p.name);
  return names;
}

}  // namespace riser
