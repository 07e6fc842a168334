#pragma once

// Stage 3a: the porosity of every gas cell from the particles (paper eqs 22-23): the exact area
// of each disk inside each cell it overlaps (wrapping through the grid's periodic sides), then the
// 2D to 3D conversion of the case, then the case's floor.

#include <cstdint>

#include "sim/case/case.hpp"
#include "sim/gas/staggered_grid.hpp"
#include "sim/particles/particle_store.hpp"

namespace riser {

struct PorositySettings {
  PorosityConversion conversion = PorosityConversion::ouyang_li_3d;
  double floor = 0.0;
};

PorositySettings porosity_settings(const Case& c);

struct PorosityReport {
  std::int64_t floored_cells = 0;  // cells whose porosity was raised to the floor
  double lowest_before_floor = 1.0;
};

// Fills the solids area fraction (1 - eps_2d) and the porosity used by the gas and the drag.
PorosityReport compute_porosity(const ParticleStore& store, const StaggeredGrid& grid,
                                const PorositySettings& settings, CellField& solids_area_fraction,
                                CellField& porosity);

}  // namespace riser
