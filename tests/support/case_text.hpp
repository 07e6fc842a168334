#pragma once

// A small valid case to start tests from, and a way to vary it with a JSON merge patch.

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "sim/case/case_json.hpp"

namespace riser::test {

// A riser with an inlet, an outlet, one species, a random bed and a feed.
inline constexpr std::string_view kMinimalCase = R"({
  "domain": {"width_m": 0.07, "height_m": 0.378},
  "boundaries": {
    "bottom": {"kind": "velocity_inlet", "inflow_velocity_m_s": 6.5},
    "top": {"kind": "outlet"}
  },
  "gas": {"density_kg_m3": 0.32, "viscosity_pa_s": 4.552e-5, "grid": {"nx": 22, "ny": 44}},
  "species": [{"name": "sand", "diameter_m": 7e-4, "density_kg_m3": 2650}],
  "initial_particles": {
    "random_beds": [{"count": 100,
                     "region": {"x_min_m": 0, "x_max_m": 0.07, "y_min_m": 0, "y_max_m": 0.03}}]
  },
  "feed": {"particles_per_s": 100, "velocity_m_s": [0, 0.5]},
  "time": {"end_s": 0.1}
})";

// The minimal case with an RFC 7396 merge patch applied. A merge patch deletes what it sets to
// null, so members to be set to null are listed by JSON pointer under "$null" in the patch.
inline std::string patched_case(std::string_view patch) {
  using Json = nlohmann::ordered_json;
  Json patch_json = Json::parse(patch);
  const Json nulls = patch_json.value("$null", Json::array());
  patch_json.erase("$null");
  Json document = Json::parse(merge_patch(kMinimalCase, patch_json.dump()));
  for (const auto& pointer : nulls)
    document[Json::json_pointer(pointer.get<std::string>())] = nullptr;
  return document.dump(2);
}

}  // namespace riser::test
