#pragma once

// Finds pairs of disks that overlap, in linear time: disks are binned into cells at least one
// largest diameter wide, and each is compared with those of its own and the 8 neighbouring
// cells. Periodic axes use the minimum image. Touching (centre distance equal to the sum of
// radii, to a relative 1e-12) is not an overlap.

#include <cstddef>
#include <span>
#include <utility>
#include <vector>

#include "sim/core/box.hpp"
#include "sim/core/vec2.hpp"

namespace riser {

struct Overlap {
  std::size_t first;   // the lower index
  std::size_t second;  // the higher index
  double distance_m;
  double contact_m;  // sum of the radii
};

// Centres must lie in [0, width] x [0, height].
std::vector<Overlap> find_overlaps(std::span<const Vec2> centres, std::span<const double> radii,
                                   const Box& box);

}  // namespace riser
