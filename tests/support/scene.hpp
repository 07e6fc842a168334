#pragma once

// Helpers for tests that run particle scenes: a case from its text or from a preset with
// overrides, the overlap checker, and energy and momentum sums.

#include <gtest/gtest.h>

#include <string>
#include <string_view>

#include "sim/case/case_json.hpp"
#include "sim/case/presets.hpp"
#include "sim/particles/overlap_check.hpp"
#include "sim/simulation.hpp"

namespace riser::test {

// The case `text` describes; fails the test when it does not validate.
inline Case parsed_case(const std::string& text) {
  const CaseParseResult result = parse_case(text);
  std::string errors;
  for (const CaseError& error : result.errors)
    errors += "\n  " + error.to_string();
  EXPECT_TRUE(result.ok()) << errors;
  return result.value.value_or(Case{});
}

// The preset `name` with a JSON merge patch applied; fails the test when it does not validate.
inline Case preset_case(std::string_view name, std::string_view patch = "{}") {
  const Preset* preset = find_preset(name);
  EXPECT_NE(preset, nullptr) << name;
  return parsed_case(merge_patch(preset->json, patch));
}

// Overlaps deeper than `relative_depth` of the contact distance, between particles or with a
// reflecting side: hard spheres never overlap, but touching pairs sit at the contact distance
// to within round-off.
inline std::size_t count_overlaps(const Simulation& scene, double relative_depth = 1e-9) {
  const ParticleStore& s = scene.particles();
  const ParticleModel& m = scene.model();
  std::size_t deep = 0;
  const auto reflects = [&m](Side side) {
    return m.sides[static_cast<std::size_t>(side)].action == SideAction::reflect;
  };
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double reach = s.radius[i] * (1.0 - relative_depth);
    const Vec2 p = s.position[i];
    if ((reflects(Side::left) && p.x < reach) ||
        (reflects(Side::right) && m.width_m - p.x < reach) ||
        (reflects(Side::bottom) && p.y < reach) ||
        (reflects(Side::top) && m.height_m - p.y < reach)) {
      ++deep;
    }
  }
  for (const Overlap& overlap : find_overlaps(
           s.position, s.radius, {m.width_m, m.height_m, m.periodic_x(), m.periodic_y()})) {
    if (overlap.distance_m < overlap.contact_m * (1.0 - relative_depth)) ++deep;
  }
  return deep;
}

inline double kinetic_energy(const ParticleStore& s) {
  double energy = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double mass = s.mass_of(i);
    const double inertia = 0.4 * mass * s.radius[i] * s.radius[i];
    energy += 0.5 * mass * norm_squared(s.velocity[i]) + 0.5 * inertia * s.spin[i] * s.spin[i];
  }
  return energy;
}

inline Vec2 momentum(const ParticleStore& s) {
  Vec2 total{};
  for (std::size_t i = 0; i < s.size(); ++i)
    total += s.mass_of(i) * s.velocity[i];
  return total;
}

}  // namespace riser::test
