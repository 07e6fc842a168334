#pragma once

// The domain as particles see it: a rectangle [0, width] x [0, height] whose axes may be
// periodic, with the minimum-image offset between two points.

#include <cmath>

#include "sim/core/vec2.hpp"

namespace riser {

struct Box {
  double width_m = 0.0;
  double height_m = 0.0;
  bool periodic_x = false;
  bool periodic_y = false;

  // The shortest offset from b to a: r = a - b, wrapped by a period along periodic axes.
  Vec2 minimum_image(Vec2 r) const {
    if (periodic_x) r.x -= width_m * std::round(r.x / width_m);
    if (periodic_y) r.y -= height_m * std::round(r.y / height_m);
    return r;
  }
};

}  // namespace riser
