// Exact disk-rectangle overlap areas (sim/models/coupling/disk_cell_overlap.cpp) against closed
// forms, a fine quadrature, and the invariant of docs/design.md section 2.6: the areas of one disk
// over all the cells of a grid sum to pi R^2.

#include "sim/models/coupling/disk_cell_overlap.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/core/rng.hpp"

namespace riser {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(DiskCellOverlap, WholeHalfAndQuarterDisks) {
  const double r = 0.35e-3;
  EXPECT_NEAR(disk_rectangle_overlap(0.0, 0.0, r, -1.0, 1.0, -1.0, 1.0), kPi * r * r,
              1e-15 * r * r);
  EXPECT_NEAR(disk_rectangle_overlap(0.0, 0.0, r, 0.0, 1.0, -1.0, 1.0), 0.5 * kPi * r * r,
              1e-15 * r * r);
  EXPECT_NEAR(disk_rectangle_overlap(0.0, 0.0, r, -1.0, 0.0, 0.0, 1.0), 0.25 * kPi * r * r,
              1e-15 * r * r);
  EXPECT_EQ(disk_rectangle_overlap(0.0, 0.0, r, r, 1.0, -1.0, 1.0), 0.0);
}

// A circular segment beyond a chord at distance h from the centre: r^2 acos(h/r) - h sqrt(r^2-h^2).
TEST(DiskCellOverlap, SegmentBeyondAChord) {
  const double r = 1.0;
  for (const double h : {-0.9, -0.3, 0.0, 0.2, 0.7, 0.99}) {
    const double segment = r * r * std::acos(h / r) - h * std::sqrt(r * r - h * h);
    EXPECT_NEAR(disk_rectangle_overlap(0.0, 0.0, r, h, 5.0, -5.0, 5.0), segment, 1e-14) << h;
    EXPECT_NEAR(disk_rectangle_overlap(0.0, 0.0, r, -5.0, 5.0, h, 5.0), segment, 1e-14) << h;
    // The disk's part below the line u = -h is the same segment, mirrored.
    EXPECT_NEAR(disk_area_below(-h, r), segment, 1e-14) << h;
  }
  EXPECT_EQ(disk_area_below(-1.5 * r, r), 0.0);
  EXPECT_NEAR(disk_area_below(1.5 * r, r), kPi * r * r, 1e-14);
}

// Midpoint quadrature across x of the length of each vertical chord inside [y0, y1], with 1e5
// points over the rectangle's span: an independent route to the area (no arcsine), accurate to
// about 1e-7 of the disk (the chord's square-root end points dominate).
double quadrature_overlap(double r, double x0, double x1, double y0, double y1) {
  constexpr int kSamples = 100000;
  const double a = std::max(x0, -r);
  const double b = std::min(x1, r);
  if (b <= a) return 0.0;
  const double h = (b - a) / kSamples;
  double area = 0.0;
  for (int k = 0; k < kSamples; ++k) {
    const double x = a + (k + 0.5) * h;
    const double half = std::sqrt(r * r - x * x);
    area += std::max(0.0, std::min(y1, half) - std::max(y0, -half)) * h;
  }
  return area;
}

TEST(DiskCellOverlap, AgreesWithQuadratureOnRandomRectangles) {
  Rng rng(7, 0);
  for (int trial = 0; trial < 20; ++trial) {
    const double x0 = rng.uniform(-1.2, 1.0);
    const double x1 = x0 + rng.uniform(0.05, 1.5);
    const double y0 = rng.uniform(-1.2, 1.0);
    const double y1 = y0 + rng.uniform(0.05, 1.5);
    const double exact = disk_rectangle_overlap(0.0, 0.0, 1.0, x0, x1, y0, y1);
    EXPECT_NEAR(exact, quadrature_overlap(1.0, x0, x1, y0, y1), 1e-6 * kPi)
        << x0 << " " << x1 << " " << y0 << " " << y1;
  }
}

TEST(DiskCellOverlap, AreasOverAllCellsSumToTheDisk) {
  Rng rng(11, 0);
  const double dx = 0.07 / 22;
  const double dy = 0.378 / 44;
  const double r = 0.6e-3;
  double worst = 0.0;
  for (int trial = 0; trial < 1000; ++trial) {
    const double cx = rng.uniform(r, 0.07 - r);
    const double cy = rng.uniform(r, 0.378 - r);
    double sum = 0.0;
    const int i0 = static_cast<int>(std::floor((cx - r) / dx));
    const int j0 = static_cast<int>(std::floor((cy - r) / dy));
    for (int i = i0; i <= i0 + 1; ++i)
      for (int j = j0; j <= j0 + 1; ++j)
        sum += disk_rectangle_overlap(cx, cy, r, i * dx, (i + 1) * dx, j * dy, (j + 1) * dy);
    worst = std::max(worst, std::fabs(sum - kPi * r * r) / (kPi * r * r));
  }
  EXPECT_LT(worst, 1e-12);
}

}  // namespace
}  // namespace riser
