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

// The coefficient c of eq 23, 1 - eps_3d = c (1 - eps_2d)^(3/2), as the paper prints it (after
// Ouyang and Li 1999): sqrt(2) / sqrt(pi sqrt 3) maps a hexagonal monolayer
// (1 - eps_2d = pi / (2 sqrt 3)) to simple cubic packing (1 - eps_3d = pi / 6 = 0.524).
inline double eq23_paper_coefficient() {
  return std::sqrt(2.0) / std::sqrt(std::numbers::pi * std::sqrt(3.0));
}

// The coefficient of Hoomans et al. (1996), 2 / sqrt(pi sqrt 3): it maps the hexagonal monolayer
// to face-centred cubic packing (1 - eps_3d = pi / (3 sqrt 2) = 0.7405).
inline double eq23_hoomans_coefficient() {
  return 2.0 / std::sqrt(std::numbers::pi * std::sqrt(3.0));
}

// 3D porosity from the 2D one (eq 23): 1 - c (1 - eps_2d)^(3/2), c one of the coefficients above.
inline double porosity_3d_from_2d(double eps_2d, double coefficient) {
  const double solids = std::max(1.0 - eps_2d, 0.0);
  return 1.0 - coefficient * solids * std::sqrt(solids);
}

}  // namespace riser
