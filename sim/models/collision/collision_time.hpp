#pragma once

// Times to contact for straight-line motion (free flight between the velocity updates of a step).

#include <algorithm>
#include <cmath>
#include <optional>

#include "sim/core/vec2.hpp"

namespace riser {

// Time until two disks with centre offset r = r_a - r_b, relative velocity v = v_a - v_b and
// contact distance s = R_a + R_b touch; none if they recede or miss. Paper eq 11 (Allen and
// Tildesley), with r^2 - s^2 where eq 11 prints (r - s)^2, in the cancellation-free form
// t = (r^2 - s^2) / (-b + sqrt(b^2 - v^2 (r^2 - s^2))), b = r.v. Touching (or, by round-off,
// slightly overlapping) disks that approach collide now.
// For touching disks, an approach within round-off is none: slower than 1e-14 of the relative
// speed |v| or of `speed_scale`, the speeds of the disks themselves (|v_a| + |v_b|). After a
// plastic collision a touching pair moves together to within the rounding of its velocities;
// an impulse that small cannot change them, and the pair would collide now again and again.
// Nor is an approach slower than `resting_approach` (m/s): the tolerance to which a solve of
// lasting contacts (contact_group.hpp) leaves them at rest.
inline std::optional<double> pair_collision_time(Vec2 r, Vec2 v, double s, double speed_scale = 0.0,
                                                 double resting_approach = 0.0) {
  const double b = dot(r, v);
  if (b >= 0.0) return std::nullopt;
  const double gap = norm_squared(r) - s * s;
  if (gap <= 0.0) {
    const double resolvable = std::max(norm_squared(v), speed_scale * speed_scale);
    const double floor = std::max(1e-28 * resolvable, resting_approach * resting_approach);
    if (b * b <= norm_squared(r) * floor) return std::nullopt;
    return 0.0;
  }
  const double discriminant = b * b - norm_squared(v) * gap;
  if (discriminant < 0.0) return std::nullopt;
  return gap / (-b + std::sqrt(discriminant));
}

// Time until a point at `distance` (> 0 inside) from a plane, moving towards it at
// `approach_speed`, is within `reach` of it; none if it does not approach. For a disk meeting a
// wall, reach is its radius; for a centre crossing a line, 0.
inline std::optional<double> plane_contact_time(double distance, double approach_speed,
                                                double reach) {
  if (approach_speed <= 0.0) return std::nullopt;
  const double gap = distance - reach;
  return gap <= 0.0 ? 0.0 : gap / approach_speed;
}

}  // namespace riser
