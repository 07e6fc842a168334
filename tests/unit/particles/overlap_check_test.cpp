// The linear-time overlap check (sim/particles/overlap_check.cpp) against all pairs.

#include "sim/particles/overlap_check.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace riser {
namespace {

std::vector<Overlap> all_pairs(const std::vector<Vec2>& centres, const std::vector<double>& radii,
                               const Box& box) {
  std::vector<Overlap> found;
  for (std::size_t j = 0; j < centres.size(); ++j) {
    for (std::size_t i = 0; i < j; ++i) {
      // Written out, not box.minimum_image, so that the reference shares no code with the check.
      double dx = centres[j].x - centres[i].x;
      double dy = centres[j].y - centres[i].y;
      if (box.periodic_x) dx -= box.width_m * std::round(dx / box.width_m);
      if (box.periodic_y) dy -= box.height_m * std::round(dy / box.height_m);
      const double contact = radii[i] + radii[j];
      if (dx * dx + dy * dy < contact * contact * (1.0 - 1e-12)) {
        found.push_back({i, j, std::hypot(dx, dy), contact});
      }
    }
  }
  return found;
}

void expect_same(const std::vector<Overlap>& a, const std::vector<Overlap>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].first, b[k].first);
    EXPECT_EQ(a[k].second, b[k].second);
  }
}

class OverlapCheck : public testing::TestWithParam<Box> {};

TEST_P(OverlapCheck, FindsExactlyThePairsThatAllPairsFinds) {
  const Box box = GetParam();
  std::mt19937_64 random(42);
  std::uniform_real_distribution<double> x(0.0, box.width_m);
  std::uniform_real_distribution<double> y(0.0, box.height_m);
  std::uniform_real_distribution<double> radius(0.2e-3, 1.0e-3);
  std::vector<Vec2> centres;
  std::vector<double> radii;
  for (int i = 0; i < 600; ++i) {
    centres.push_back({x(random), y(random)});
    radii.push_back(radius(random));
  }
  const std::vector<Overlap> expected = all_pairs(centres, radii, box);
  ASSERT_GT(expected.size(), 10U);  // the sample must exercise the check
  expect_same(find_overlaps(centres, radii, box), expected);
}

INSTANTIATE_TEST_SUITE_P(Boxes, OverlapCheck,
                         testing::Values(Box{0.05, 0.05, false, false}, Box{0.05, 0.05, true, true},
                                         Box{0.003, 0.4, true, false},
                                         Box{0.4, 0.0025, false, true}));

TEST(OverlapCheck, TouchingIsNotOverlap) {
  const std::vector<Vec2> centres = {{0.01, 0.01}, {0.012, 0.01}};
  const std::vector<double> radii = {1e-3, 1e-3};
  EXPECT_TRUE(find_overlaps(centres, radii, {0.1, 0.1, false, false}).empty());
}

TEST(OverlapCheck, PeriodicImagesOverlapAcrossTheSeam) {
  const std::vector<Vec2> centres = {{0.0002, 0.05}, {0.0997, 0.05}};
  const std::vector<double> radii = {3.5e-4, 3.5e-4};
  EXPECT_EQ(find_overlaps(centres, radii, {0.1, 0.1, true, false}).size(), 1U);
  EXPECT_TRUE(find_overlaps(centres, radii, {0.1, 0.1, false, false}).empty());
}

}  // namespace
}  // namespace riser
