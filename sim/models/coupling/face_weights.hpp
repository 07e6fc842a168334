#pragma once

// Weights that interpolate a staggered-face gas velocity to a point, and spread a point force back
// onto the faces the gas solves (paper eqs 20-21 with docs/design.md section 2.5). Both are
// bilinear on the lattice of the faces of one velocity component, and they part at the sides:
// - the interpolation runs on to the side's own value, so that a particle next to a wall sees the
//   gas slowing to the wall: the prescribed normal velocity on the boundary faces of walls and
//   inlets, and the tangential velocity of the side (no slip: the wall's surface speed, 0 for an
//   inlet) half a cell beyond the last faces along it; at an outlet (zero gradient) it stays at
//   the last solved faces;
// - the spreading keeps to the solved faces (a boundary face has no momentum equation to take a
//   force), clamped at the last ones, so the gas receives all of the force the particle takes.
// The coupling (sim/step/momentum_exchange.hpp) keeps the sides' part of the interpolated
// velocity (and any undisturbed-velocity correction) fixed over a step, so the two forces still
// cancel to round-off.

#include <array>
#include <cstdint>

#include "sim/case/case.hpp"
#include "sim/gas/staggered_grid.hpp"

namespace riser {

// What one end of a non-periodic lattice meets: nothing (zero gradient, the weights clamp), a
// boundary face whose velocity the side prescribes, or the side's own tangential velocity.
struct LatticeEnd {
  enum class Kind { clamp, boundary_face, side_velocity };
  Kind kind = Kind::clamp;
  double coordinate = 0.0;    // where the end's value holds
  std::int32_t index = 0;     // boundary_face: its index along the axis
  double velocity_m_s = 0.0;  // side_velocity
};

// Lattice points k * spacing + offset for k in [first, last], periodic with `period` points or
// ending in `low` and `high`.
struct AxisLattice {
  double offset = 0.0;
  double spacing = 1.0;
  std::int32_t first = 0;
  std::int32_t last = 0;
  bool periodic = false;
  std::int32_t period = 0;
  LatticeEnd low{};
  LatticeEnd high{};
};

// Two lattice points along one axis with their interpolation and spreading weights, and the
// interpolation weight of the end between the coordinate and the lattice (0 inside it).
struct AxisWeights {
  std::array<std::int32_t, 2> index{};
  std::array<double, 2> weight{};
  std::array<double, 2> spread{};
  double end_weight = 0.0;
  const LatticeEnd* end = nullptr;  // the end carrying end_weight, or null
};

AxisWeights axis_weights(const AxisLattice& lattice, double coordinate);

template <typename Face>
struct FaceWeights {
  std::array<Face, 4> face{};           // solved faces
  std::array<double, 4> weight{};       // interpolation weights on them
  std::array<double, 4> spread{};       // spreading weights on them: sum to 1, or all 0 where the
                                        // gas solves no such face
  std::array<Face, 2> boundary_face{};  // prescribed boundary faces the interpolation reads
  std::array<double, 2> boundary_weight{};  // their weights
  double side_velocity_m_s = 0.0;  // weight times tangential velocity of the sides it reaches
};

class FaceInterpolation {
 public:
  // The solved faces: u faces i in [1, nx - 1] unless the grid is periodic in x, v faces j in
  // [1, ny - 1] unless it is periodic in y; `sides` says what lies beyond them.
  FaceInterpolation(const StaggeredGrid& grid, const Boundaries& sides);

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

// The part of the interpolated velocity that comes from the sides (boundary faces and side
// velocities), which the coupling holds fixed over a step.
template <typename Face>
double side_part(const Field<Face>& velocity, const FaceWeights<Face>& w) {
  double value = w.side_velocity_m_s;
  for (std::size_t k = 0; k < 2; ++k)
    if (w.boundary_weight[k] != 0.0) value += w.boundary_weight[k] * velocity[w.boundary_face[k]];
  return value;
}

// The part that comes from the solved faces.
template <typename Face>
double solved_part(const Field<Face>& velocity, const FaceWeights<Face>& w) {
  double value = 0.0;
  for (std::size_t k = 0; k < 4; ++k)
    value += w.weight[k] * velocity[w.face[k]];
  return value;
}

// The gas velocity at the point (eq 20's u at the particle).
template <typename Face>
double interpolate(const Field<Face>& velocity, const FaceWeights<Face>& w) {
  return solved_part(velocity, w) + side_part(velocity, w);
}

// The spreading-weighted mean of a field that lives on the solved faces only (a force per
// volume), at the point.
template <typename Face>
double spread_mean(const Field<Face>& field, const FaceWeights<Face>& w) {
  double value = 0.0;
  for (std::size_t k = 0; k < 4; ++k)
    value += w.spread[k] * field[w.face[k]];
  return value;
}

}  // namespace riser
