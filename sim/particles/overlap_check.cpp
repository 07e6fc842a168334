#include "sim/particles/overlap_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace riser {
namespace {

std::int64_t cell_of(double coordinate, double cell_size, std::int64_t cells) {
  const auto cell = static_cast<std::int64_t>(std::floor(coordinate / cell_size));
  return std::clamp<std::int64_t>(cell, 0, cells - 1);
}

}  // namespace

std::vector<Overlap> find_overlaps(std::span<const Vec2> centres, std::span<const double> radii,
                                   const Box& box) {
  std::vector<Overlap> overlaps;
  if (centres.empty()) return overlaps;
  const double largest = 2.0 * *std::max_element(radii.begin(), radii.end());
  // Cells no smaller than the largest diameter; only occupied cells cost memory.
  const auto cells_along = [largest](double extent) {
    if (largest <= 0.0) return std::int64_t{1};
    return std::max<std::int64_t>(1, static_cast<std::int64_t>(std::floor(extent / largest)));
  };
  const std::int64_t nx = cells_along(box.width_m);
  const std::int64_t ny = cells_along(box.height_m);
  const double cell_w = box.width_m / static_cast<double>(nx);
  const double cell_h = box.height_m / static_cast<double>(ny);

  std::vector<std::pair<std::int64_t, std::size_t>> binned;
  binned.reserve(centres.size());
  for (std::size_t i = 0; i < centres.size(); ++i) {
    const std::int64_t cx = cell_of(centres[i].x, cell_w, nx);
    const std::int64_t cy = cell_of(centres[i].y, cell_h, ny);
    binned.emplace_back(cy * nx + cx, i);
  }
  std::sort(binned.begin(), binned.end());

  std::vector<std::int64_t> neighbours;
  for (std::size_t i = 0; i < centres.size(); ++i) {
    const std::int64_t cx = cell_of(centres[i].x, cell_w, nx);
    const std::int64_t cy = cell_of(centres[i].y, cell_h, ny);
    neighbours.clear();
    for (std::int64_t dy = -1; dy <= 1; ++dy) {
      for (std::int64_t dx = -1; dx <= 1; ++dx) {
        std::int64_t x = cx + dx;
        std::int64_t y = cy + dy;
        if (box.periodic_x) x = (x + nx) % nx;
        if (box.periodic_y) y = (y + ny) % ny;
        if (x < 0 || x >= nx || y < 0 || y >= ny) continue;
        neighbours.push_back(y * nx + x);
      }
    }
    std::sort(neighbours.begin(), neighbours.end());
    neighbours.erase(std::unique(neighbours.begin(), neighbours.end()), neighbours.end());
    for (const std::int64_t key : neighbours) {
      const auto first = std::lower_bound(binned.begin(), binned.end(), std::pair{key, i + 1});
      for (auto it = first; it != binned.end() && it->first == key; ++it) {
        const std::size_t j = it->second;
        const Vec2 r = box.minimum_image(centres[j] - centres[i]);
        const double dx = r.x;
        const double dy = r.y;
        const double contact = radii[i] + radii[j];
        const double distance_squared = dx * dx + dy * dy;
        if (distance_squared < contact * contact * (1.0 - 1e-12)) {
          overlaps.push_back({i, j, std::sqrt(distance_squared), contact});
        }
      }
    }
  }
  std::sort(overlaps.begin(), overlaps.end(), [](const Overlap& a, const Overlap& b) {
    return std::pair{a.second, a.first} < std::pair{b.second, b.first};
  });
  return overlaps;
}

}  // namespace riser
