#include "sim/models/coupling/face_weights.hpp"

#include <algorithm>
#include <cmath>

#include "sim/gas/boundary_faces.hpp"

namespace riser {
namespace {

// A side's prescribed normal velocity sits on the boundary face `index` at `coordinate`; an
// outlet's is computed by the solver, so the weights clamp there.
LatticeEnd normal_end(const Boundary& side, double coordinate, std::int32_t index) {
  if (side.kind == BoundaryKind::wall || side.kind == BoundaryKind::velocity_inlet)
    return {LatticeEnd::Kind::boundary_face, coordinate, index, 0.0};
  return {};
}

// The faces of the normal velocity along a non-periodic axis of `cells` cells: the solved ones
// 1 .. cells - 1, between the sides' boundary faces 0 and `cells`.
AxisLattice normal_lattice(double spacing, std::int32_t cells, const Boundary& low,
                           const Boundary& high) {
  return {0.0,
          spacing,
          1,
          cells - 1,
          false,
          0,
          normal_end(low, 0.0, 0),
          normal_end(high, cells * spacing, cells)};
}

LatticeEnd tangential_end(const Boundary& side, double coordinate) {
  const std::optional<double> velocity = tangential_velocity(side);
  if (!velocity) return {};
  return {LatticeEnd::Kind::side_velocity, coordinate, 0, *velocity};
}

template <typename Face>
class Combination {
 public:
  explicit Combination(FaceWeights<Face>& w) : w_(w) {}

  // The interpolation weight of one point of the stencil that lies on an end.
  void add_end_point(const LatticeEnd& end, Face face, double weight) {
    if (weight == 0.0) return;
    if (end.kind == LatticeEnd::Kind::side_velocity) {
      w_.side_velocity_m_s += weight * end.velocity_m_s;
      return;
    }
    for (std::size_t k = 0; k < used_; ++k) {
      if (w_.boundary_face[k] == face) {
        w_.boundary_weight[k] += weight;
        return;
      }
    }
    w_.boundary_face[used_] = face;
    w_.boundary_weight[used_] = weight;
    ++used_;
  }

 private:
  FaceWeights<Face>& w_;
  std::size_t used_ = 0;  // at most 2: one axis of each component ends in boundary faces
};

template <typename Face, typename FaceOf>
FaceWeights<Face> combine(const AxisWeights& x, const AxisWeights& y, FaceOf face_of) {
  FaceWeights<Face> w;
  for (std::size_t a = 0; a < 2; ++a) {
    for (std::size_t b = 0; b < 2; ++b) {
      w.face[2 * b + a] = face_of(x.index[a], y.index[b]);
      w.weight[2 * b + a] = x.weight[a] * y.weight[b];
      w.spread[2 * b + a] = x.spread[a] * y.spread[b];
    }
  }
  Combination<Face> ends(w);
  if (x.end) {
    for (std::size_t b = 0; b < 2; ++b)
      ends.add_end_point(*x.end, face_of(x.end->index, y.index[b]), x.end_weight * y.weight[b]);
  }
  if (y.end) {
    for (std::size_t a = 0; a < 2; ++a)
      ends.add_end_point(*y.end, face_of(x.index[a], y.end->index), x.weight[a] * y.end_weight);
  }
  if (x.end && y.end) {
    // A corner: one axis of each component ends in boundary faces, the other in a side velocity.
    const LatticeEnd& corner = x.end->kind == LatticeEnd::Kind::side_velocity ? *x.end : *y.end;
    ends.add_end_point(corner, face_of(x.end->index, y.end->index), x.end_weight * y.end_weight);
  }
  return w;
}

}  // namespace

AxisWeights axis_weights(const AxisLattice& lattice, double coordinate) {
  const double s = (coordinate - lattice.offset) / lattice.spacing;
  const double below = std::floor(s);
  const double t = s - below;
  const auto k = static_cast<std::int32_t>(below);
  AxisWeights w;
  if (lattice.periodic) {
    w.index = {periodic_index(k, lattice.period), periodic_index(k + 1, lattice.period)};
    w.weight = w.spread = {1.0 - t, t};
    return w;
  }
  if (k >= lattice.first && k < lattice.last) {
    w.index = {k, k + 1};
    w.weight = w.spread = {1.0 - t, t};
    return w;
  }
  const bool low = k < lattice.first;
  const LatticeEnd& end = low ? lattice.low : lattice.high;
  const std::int32_t edge = low ? lattice.first : lattice.last;
  w.index = {edge, edge};
  w.spread = {1.0, 0.0};
  w.weight = {1.0, 0.0};
  if (end.kind == LatticeEnd::Kind::clamp) return w;
  // Linear from the end's value to the edge point, and the end's value beyond the end.
  const double edge_coordinate = lattice.offset + edge * lattice.spacing;
  const double toward_edge =
      std::clamp((coordinate - end.coordinate) / (edge_coordinate - end.coordinate), 0.0, 1.0);
  w.weight = {toward_edge, 0.0};
  w.end_weight = 1.0 - toward_edge;
  w.end = &end;
  return w;
}

FaceInterpolation::FaceInterpolation(const StaggeredGrid& grid, const Boundaries& sides)
    : grid_(grid) {
  const bool periodic_x = grid.periodic_x();
  const bool periodic_y = grid.periodic_y();
  const std::int32_t nx = grid.nx();
  const std::int32_t ny = grid.ny();
  const double dx = grid.dx();
  const double dy = grid.dy();
  const double width = nx * dx;
  const double height = ny * dy;
  u_x_ = periodic_x ? AxisLattice{0.0, dx, 0, nx - 1, true, nx, {}, {}}
                    : normal_lattice(dx, nx, sides.left, sides.right);
  u_y_ = AxisLattice{0.5 * dy, dy, 0, ny - 1, periodic_y, ny};
  v_x_ = AxisLattice{0.5 * dx, dx, 0, nx - 1, periodic_x, nx};
  v_y_ = periodic_y ? AxisLattice{0.0, dy, 0, ny - 1, true, ny, {}, {}}
                    : normal_lattice(dy, ny, sides.bottom, sides.top);
  if (!periodic_y) {
    u_y_.low = tangential_end(sides.bottom, 0.0);
    u_y_.high = tangential_end(sides.top, height);
  }
  if (!periodic_x) {
    v_x_.low = tangential_end(sides.left, 0.0);
    v_x_.high = tangential_end(sides.right, width);
  }
}

FaceWeights<UFaceIdx> FaceInterpolation::u_weights(double x, double y) const {
  if (!has_u_faces()) return {};
  return combine<UFaceIdx>(axis_weights(u_x_, x), axis_weights(u_y_, y),
                           [this](std::int32_t i, std::int32_t j) { return grid_.u_face(i, j); });
}

FaceWeights<VFaceIdx> FaceInterpolation::v_weights(double x, double y) const {
  if (!has_v_faces()) return {};
  return combine<VFaceIdx>(axis_weights(v_x_, x), axis_weights(v_y_, y),
                           [this](std::int32_t i, std::int32_t j) { return grid_.v_face(i, j); });
}

}  // namespace riser
