#pragma once

// The faces on the sides of the gas domain that are not periodic, visited in one place for
// everything that treats them side by side: imposing the normal velocity of walls, inlets and
// outlets, balancing the outflow, and counting the net inflow.

#include <cstdint>
#include <optional>

#include "sim/case/case.hpp"
#include "sim/gas/staggered_grid.hpp"

namespace riser {

// Tangential gas velocity a side imposes (walls their surface speed, inlets none), or nothing
// for an outlet, where the tangential velocity has zero normal gradient.
inline std::optional<double> tangential_velocity(const Boundary& b) {
  switch (b.kind) {
    case BoundaryKind::wall:
      return b.wall_tangential_velocity_m_s;
    case BoundaryKind::velocity_inlet:
      return 0.0;
    case BoundaryKind::outlet:
    case BoundaryKind::periodic:
      return std::nullopt;
  }
  return std::nullopt;
}

struct BoundaryFace {
  const Boundary& side;
  double inward = 1.0;   // +1 where a positive velocity enters the domain, -1 where it leaves
  double along_m = 0.0;  // position of the face's centre along its side
  double eps = 1.0;      // porosity of the cell inside
  double length_m = 0.0;
};

// visit(const BoundaryFace&, velocity, inner) for every normal-velocity face on a non-periodic
// side: `velocity` the face's value (a reference into u or v, const when they are), `inner` the
// value of the next face inwards.
template <typename UField, typename VField, typename Visit>
void for_each_boundary_face(const StaggeredGrid& g, const Boundaries& b, const CellField& eps,
                            UField& u, VField& v, Visit&& visit) {
  const std::int32_t nx = g.nx();
  const std::int32_t ny = g.ny();
  if (!g.periodic_x()) {
    for (std::int32_t j = 0; j < ny; ++j) {
      const double y = (j + 0.5) * g.dy();
      visit(BoundaryFace{b.left, 1.0, y, eps[g.cell(0, j)], g.dy()}, u[g.u_face(0, j)],
            u[g.u_face(1, j)]);
      visit(BoundaryFace{b.right, -1.0, y, eps[g.cell(nx - 1, j)], g.dy()}, u[g.u_face(nx, j)],
            u[g.u_face(nx - 1, j)]);
    }
  }
  if (!g.periodic_y()) {
    for (std::int32_t i = 0; i < nx; ++i) {
      const double x = (i + 0.5) * g.dx();
      visit(BoundaryFace{b.bottom, 1.0, x, eps[g.cell(i, 0)], g.dx()}, v[g.v_face(i, 0)],
            v[g.v_face(i, 1)]);
      visit(BoundaryFace{b.top, -1.0, x, eps[g.cell(i, ny - 1)], g.dx()}, v[g.v_face(i, ny)],
            v[g.v_face(i, ny - 1)]);
    }
  }
}

}  // namespace riser
