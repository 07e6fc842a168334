// Face interpolation and spreading weights (sim/models/coupling/face_weights.cpp). The spreading
// weights sum to one, never touch a boundary face with a prescribed velocity, and wrap through
// periodic sides. The interpolation reproduces constant and linear fields exactly up to the sides,
// where it runs on to the no-slip value of a wall (moving or not), the tangential velocity of an
// inlet (0) and the prescribed normal velocity on the boundary faces; at an outlet it keeps the
// last solved faces (zero gradient). Bilinear interpolation is exact for linear fields, so the
// tolerances are round-off.

#include "sim/models/coupling/face_weights.hpp"

#include <gtest/gtest.h>

#include "sim/core/rng.hpp"

namespace riser {
namespace {

constexpr double kWidth = 0.07;
constexpr double kHeight = 0.378;
const StaggeredGrid kGrid(10, 20, kWidth, kHeight);

// The paper's riser: walls left and right, an inlet at the bottom, an outlet at the top.
Boundaries riser_sides() {
  Boundaries b;
  b.bottom.kind = BoundaryKind::velocity_inlet;
  b.bottom.inflow_velocity_m_s = 6.5;
  b.top.kind = BoundaryKind::outlet;
  return b;
}

// Four walls sliding along themselves at the given speeds.
Boundaries moving_walls(double left, double right, double bottom, double top) {
  Boundaries b;
  b.left.wall_tangential_velocity_m_s = left;
  b.right.wall_tangential_velocity_m_s = right;
  b.bottom.wall_tangential_velocity_m_s = bottom;
  b.top.wall_tangential_velocity_m_s = top;
  return b;
}

Boundaries periodic_sides() {
  Boundaries b;
  for (Boundary* side : {&b.left, &b.right, &b.bottom, &b.top})
    side->kind = BoundaryKind::periodic;
  return b;
}

template <typename Face>
double spread_sum(const FaceWeights<Face>& w) {
  return w.spread[0] + w.spread[1] + w.spread[2] + w.spread[3];
}

// u faces sit at (i dx, (j + 1/2) dy), v faces at ((i + 1/2) dx, j dy).
template <typename Profile>
UFaceField u_field_of(Profile profile) {
  UFaceField u = kGrid.u_field();
  for (std::int32_t j = 0; j < kGrid.ny(); ++j)
    for (std::int32_t i = 0; i <= kGrid.nx(); ++i)
      u[kGrid.u_face(i, j)] = profile(i * kGrid.dx(), (j + 0.5) * kGrid.dy());
  return u;
}

template <typename Profile>
VFaceField v_field_of(Profile profile) {
  VFaceField v = kGrid.v_field();
  for (std::int32_t j = 0; j <= kGrid.ny(); ++j)
    for (std::int32_t i = 0; i < kGrid.nx(); ++i)
      v[kGrid.v_face(i, j)] = profile((i + 0.5) * kGrid.dx(), j * kGrid.dy());
  return v;
}

TEST(FaceWeights, SpreadingSumsToOneOnSolvedFacesOnly) {
  const FaceInterpolation faces(kGrid, riser_sides());
  Rng rng(3, 0);
  for (int k = 0; k < 10000; ++k) {
    const double x = rng.uniform(0.0, kWidth);
    const double y = rng.uniform(0.0, kHeight);
    const auto u = faces.u_weights(x, y);
    const auto v = faces.v_weights(x, y);
    EXPECT_NEAR(spread_sum(u), 1.0, 1e-14);
    EXPECT_NEAR(spread_sum(v), 1.0, 1e-14);
    for (std::size_t q = 0; q < 4; ++q) {
      const std::int32_t i = u.face[q].value % (kGrid.nx() + 1);
      if (u.spread[q] != 0.0 || u.weight[q] != 0.0) {
        EXPECT_TRUE(i >= 1 && i <= kGrid.nx() - 1) << i;
      }
      const std::int32_t j = v.face[q].value / kGrid.nx();
      if (v.spread[q] != 0.0 || v.weight[q] != 0.0) {
        EXPECT_TRUE(j >= 1 && j <= kGrid.ny() - 1) << j;
      }
    }
  }
}

TEST(FaceWeights, ConstantFieldsAreExactUpToTheSides) {
  // Walls that slide at the gas's own speed: every value the interpolation reads is 1.
  const FaceInterpolation faces(kGrid, moving_walls(1.0, 1.0, 1.0, 1.0));
  const UFaceField u = u_field_of([](double, double) { return 1.0; });
  const VFaceField v = v_field_of([](double, double) { return 1.0; });
  Rng rng(4, 0);
  for (int k = 0; k < 10000; ++k) {
    const double x = rng.uniform(0.0, kWidth);
    const double y = rng.uniform(0.0, kHeight);
    EXPECT_NEAR(interpolate(u, faces.u_weights(x, y)), 1.0, 1e-13);
    EXPECT_NEAR(interpolate(v, faces.v_weights(x, y)), 1.0, 1e-13);
  }
}

TEST(FaceWeights, LinearProfilesNextToNoSlipWallsAreExact) {
  // Couette-like profiles: v = a x vanishes on the left wall and meets the right wall, which
  // slides at a W; u = b y vanishes on the bottom wall and meets the top, sliding at b H. The
  // half cells between the last faces and the walls are where the old clamped weights saw the
  // first interior value instead.
  constexpr double a = 30.0;
  constexpr double b = -4.0;
  const FaceInterpolation faces(kGrid, moving_walls(0.0, a * kWidth, 0.0, b * kHeight));
  const UFaceField u = u_field_of([](double, double y) { return b * y; });
  const VFaceField v = v_field_of([](double x, double) { return a * x; });
  for (const double x : {1e-5, 0.25 * kGrid.dx(), 0.5 * kGrid.dx(), 0.03, kWidth - 1e-4}) {
    for (const double y : {2e-5, 0.3 * kGrid.dy(), 0.2, kHeight - 0.1 * kGrid.dy()}) {
      EXPECT_NEAR(interpolate(v, faces.v_weights(x, y)), a * x, 1e-12) << x << " " << y;
      EXPECT_NEAR(interpolate(u, faces.u_weights(x, y)), b * y, 1e-12) << x << " " << y;
    }
  }
}

TEST(FaceWeights, NormalVelocityRunsOnToTheBoundaryFaces) {
  // The normal velocity between a side and the first solved face comes from the side's boundary
  // face, whatever the side prescribes there (0 on a wall, the inflow on an inlet).
  const FaceInterpolation faces(kGrid, riser_sides());
  const UFaceField u = u_field_of([](double x, double y) { return 2.0 * x - 3.0 * y; });
  const VFaceField v = v_field_of([](double x, double y) { return 6.5 + x + 5.0 * y; });
  Rng rng(5, 0);
  for (int k = 0; k < 1000; ++k) {
    const double x = rng.uniform(0.0, kWidth);
    const double y = rng.uniform(0.5 * kGrid.dy(), kHeight - kGrid.dy());
    EXPECT_NEAR(interpolate(u, faces.u_weights(x, y)), 2.0 * x - 3.0 * y, 1e-13);
  }
  for (int k = 0; k < 1000; ++k) {
    const double x = rng.uniform(0.5 * kGrid.dx(), kWidth - 0.5 * kGrid.dx());
    const double y = rng.uniform(0.0, kHeight - kGrid.dy());
    EXPECT_NEAR(interpolate(v, faces.v_weights(x, y)), 6.5 + x + 5.0 * y, 1e-13);
  }
}

TEST(FaceWeights, InterpolationClampsAtAnOutlet) {
  // Zero normal gradient: above the last solved faces the gas velocity is theirs.
  const FaceInterpolation faces(kGrid, riser_sides());
  const UFaceField u = u_field_of([](double, double y) { return y; });
  const VFaceField v = v_field_of([](double, double y) { return y; });
  const double x = 0.5 * kWidth + 0.25 * kGrid.dx();
  const double y = kHeight - 0.2 * kGrid.dy();
  EXPECT_NEAR(interpolate(v, faces.v_weights(x, y)), kHeight - kGrid.dy(), 1e-13);
  EXPECT_NEAR(interpolate(u, faces.u_weights(x, y)), kHeight - 0.5 * kGrid.dy(), 1e-13);
}

TEST(FaceWeights, PeriodicSidesWrap) {
  const StaggeredGrid periodic(10, 20, 0.07, 0.378, true, true);
  const FaceInterpolation faces(periodic, periodic_sides());
  const double x = 0.07 - 0.25 * periodic.dx();  // three quarters of the way to the wrapped face 0
  const auto u = faces.u_weights(x, 0.5 * periodic.dy());
  double on_face_zero = 0.0;
  for (std::size_t q = 0; q < 4; ++q)
    if (u.face[q] == periodic.u_face(0, 0)) on_face_zero += u.spread[q];
  EXPECT_NEAR(on_face_zero, 0.75, 1e-12);
  const auto v = faces.v_weights(0.5 * periodic.dx(), 0.378 - 0.5 * periodic.dy());
  double on_row_zero = 0.0;
  for (std::size_t q = 0; q < 4; ++q)
    if (v.face[q] == periodic.v_face(0, 0)) on_row_zero += v.spread[q];
  EXPECT_NEAR(on_row_zero, 0.5, 1e-12);
}

TEST(FaceWeights, OneColumnHasNoUFacesAndZeroWeights) {
  const StaggeredGrid column(1, 10, 0.01, 0.1);
  const FaceInterpolation faces(column, riser_sides());
  EXPECT_FALSE(faces.has_u_faces());
  EXPECT_EQ(spread_sum(faces.u_weights(0.005, 0.05)), 0.0);
  EXPECT_NEAR(spread_sum(faces.v_weights(0.005, 0.05)), 1.0, 1e-14);
}

}  // namespace
}  // namespace riser
