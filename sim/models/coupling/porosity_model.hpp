#pragma once

// Porosity of a gas cell from the particle area inside it (paper section 3.3).

#include <algorithm>
#include <cmath>
#include <numbers>

namespace riser {

// Porosity on an area basis: one minus the solids area fraction (eq 22).
constexpr double porosity_2d(double solids_area_m2, double cell_area_m2) {
  return 1.0 - solids_area_m2 / cell_area_m2;
}

// 3D porosity from the 2D one (eq 23, after Ouyang and Li 1999); it maps a hexagonal monolayer
// (1 - eps_2d = pi / (2 sqrt 3)) to a simple cubic packing (1 - eps_3d = pi / 6).
inline double porosity_3d_from_2d(double eps_2d) {
  const double coefficient = std::sqrt(2.0) / std::sqrt(std::numbers::pi * std::sqrt(3.0));
  const double solids = std::max(1.0 - eps_2d, 0.0);
  return 1.0 - coefficient * solids * std::sqrt(solids);
}

}  // namespace riser
