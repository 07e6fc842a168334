#pragma once

// Weights that interpolate a staggered-face field to a point, and spread a point force back onto
// the same faces (paper eqs 20-21 with docs/design.md section 2.5): bilinear on the lattice of the
// faces whose momentum the gas solves (boundary faces with prescribed velocity are left out, and
// the weights renormalised onto the solved ones), so the force the particles take from the gas is
// exactly the force the gas receives.

#include <array>
#include <cstdint>

#include "sim/gas/staggered_grid.hpp"

namespace riser {

// Two lattice points along one axis and their weights (equal points when clamped at an end).
struct AxisWeights {
  std::array<std::int32_t, 2> index{};
  std::array<double, 2> weight{};
};

// Lattice points k * spacing + offset for k in [first, last], periodic with `period` points or
// clamped at the ends.
struct AxisLattice {
  double offset = 0.0;
  double spacing = 1.0;
  std::int32_t first = 0;
  std::int32_t last = 0;
  bool periodic = false;
  std::int32_t period = 0;
};

AxisWeights axis_weights(const AxisLattice& lattice, double coordinate);

template <typename Face>
struct FaceWeights {
  std::array<Face, 4> face{};
  std::array<double, 4> weight{};  // sum to 1, or all 0 where the gas solves no such face
};

class FaceInterpolation {
 public:
  // The solved faces: u faces i in [1, nx - 1] unless the grid is periodic in x, v faces j in
  // [1, ny - 1] unless it is periodic in y.
  explicit FaceInterpolation(const StaggeredGrid& grid);

  FaceWeights<UFaceIdx> u_weights(double x, double y) const;
  FaceWeights<VFaceIdx> v_weights(double x, double y) const;
  // Whether the gas solves any u (v) faces at all (a single column of cells has no u faces).
  bool has_u_faces() const { return u_x_.first <= u_x_.last; }
  bool has_v_faces() const { return v_y_.first <= v_y_.last; }

 private:
  StaggeredGrid grid_;
  AxisLattice u_x_;
  AxisLattice u_y_;
  AxisLattice v_x_;
  AxisLattice v_y_;
};

template <typename Face>
double interpolate(const Field<Face>& field, const FaceWeights<Face>& w) {
  double value = 0.0;
  for (std::size_t k = 0; k < 4; ++k)
    value += w.weight[k] * field[w.face[k]];
  return value;
}

}  // namespace riser
