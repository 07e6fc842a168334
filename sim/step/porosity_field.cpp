#include "sim/step/porosity_field.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/models/coupling/disk_cell_overlap.hpp"
#include "sim/models/coupling/porosity_model.hpp"

namespace riser {
namespace {

// Whether area at cell (i, j) lies in the domain: inside the grid or across a periodic side
// (the grid's neighbour_cell then names the cell that holds it).
bool in_domain(std::int32_t i, std::int32_t j, const StaggeredGrid& grid) {
  return (grid.periodic_x() || (i >= 0 && i < grid.nx())) &&
         (grid.periodic_y() || (j >= 0 && j < grid.ny()));
}

// Adds the area of one disk to the cells it overlaps. Cells are at least a diameter wide (the
// case validation checks it), so a disk touches at most 2 x 2 cells, or 3 x 3 with the images
// of a periodic wrap. Most disks lie inside one cell, or cross one grid line, where the areas
// are the disk and a circular segment, without the four corner terms of the general overlap.
void add_disk(Vec2 centre, double r, const StaggeredGrid& grid, CellField& area) {
  const double dx = grid.dx();
  const double dy = grid.dy();
  const auto first_i = static_cast<std::int32_t>(std::floor((centre.x - r) / dx));
  const auto last_i = static_cast<std::int32_t>(std::floor((centre.x + r) / dx));
  const auto first_j = static_cast<std::int32_t>(std::floor((centre.y - r) / dy));
  const auto last_j = static_cast<std::int32_t>(std::floor((centre.y + r) / dy));
  const auto add = [&](std::int32_t i, std::int32_t j, double value) {
    if (in_domain(i, j, grid)) area[grid.neighbour_cell(i, j)] += value;
  };
  const double disk = std::numbers::pi * r * r;
  if (first_i == last_i && first_j == last_j) {
    add(first_i, first_j, disk);
    return;
  }
  if (first_j == last_j && last_i == first_i + 1) {
    const double left = disk_area_below(last_i * dx - centre.x, r);
    add(first_i, first_j, left);
    add(last_i, first_j, disk - left);
    return;
  }
  if (first_i == last_i && last_j == first_j + 1) {
    const double below = disk_area_below(last_j * dy - centre.y, r);
    add(first_i, first_j, below);
    add(first_i, last_j, disk - below);
    return;
  }
  for (std::int32_t j = first_j; j <= last_j; ++j) {
    for (std::int32_t i = first_i; i <= last_i; ++i) {
      add(i, j,
          disk_rectangle_overlap(centre.x, centre.y, r, i * dx, (i + 1) * dx, j * dy,
                                 (j + 1) * dy));
    }
  }
}

}  // namespace

PorositySettings porosity_settings(const Case& c) {
  return {c.coupling.porosity_conversion, c.coupling.porosity_floor};
}

PorosityReport compute_porosity(const ParticleStore& store, const StaggeredGrid& grid,
                                const PorositySettings& settings, CellField& solids_area_fraction,
                                CellField& porosity) {
  solids_area_fraction.values().assign(static_cast<std::size_t>(grid.cell_count()), 0.0);
  for (std::size_t p = 0; p < store.size(); ++p)
    add_disk(store.position[p], store.radius[p], grid, solids_area_fraction);
  const double cell_area = grid.dx() * grid.dy();
  porosity.values().assign(static_cast<std::size_t>(grid.cell_count()), 1.0);
  PorosityReport report;
  for (std::size_t c = 0; c < porosity.size(); ++c) {
    double& solids = solids_area_fraction.values()[c];
    const double eps_2d = porosity_2d(solids, cell_area);
    solids /= cell_area;
    double eps = eps_2d;
    if (settings.conversion == PorosityConversion::ouyang_li_3d)
      eps = porosity_3d_from_2d(eps_2d, eq23_paper_coefficient());
    if (settings.conversion == PorosityConversion::hoomans_fcc)
      eps = porosity_3d_from_2d(eps_2d, eq23_hoomans_coefficient());
    report.lowest_before_floor = std::min(report.lowest_before_floor, eps);
    if (eps < settings.floor) {
      eps = settings.floor;
      ++report.floored_cells;
    }
    porosity.values()[c] = eps;
  }
  return report;
}

}  // namespace riser
