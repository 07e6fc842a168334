// Times to contact (sim/models/collision/collision_time.hpp), paper eq 11 in its
// cancellation-free form.

#include "sim/models/collision/collision_time.hpp"

#include <gtest/gtest.h>

namespace riser {
namespace {

TEST(PairCollisionTime, HeadOnApproachMeetsAtTheGapOverTheClosingSpeed) {
  // Centres 1 m apart, contact at 0.2 m, closing at 2 m/s: 0.4 s.
  const auto t = pair_collision_time({1.0, 0.0}, {-2.0, 0.0}, 0.2);
  ASSERT_TRUE(t.has_value());
  EXPECT_DOUBLE_EQ(*t, 0.4);
}

TEST(PairCollisionTime, RecedingOrMissingPairsNeverMeet) {
  EXPECT_FALSE(pair_collision_time({1.0, 0.0}, {2.0, 0.0}, 0.2).has_value());
  // Passing with an impact parameter of 0.5 > 0.2.
  EXPECT_FALSE(pair_collision_time({1.0, 0.5}, {-1.0, 0.0}, 0.2).has_value());
  EXPECT_FALSE(pair_collision_time({1.0, 0.0}, {0.0, 0.0}, 0.2).has_value());
}

TEST(PairCollisionTime, GrazingAtTheImpactParameterOfContact) {
  // Impact parameter b, contact s: the path meets at x = sqrt(s^2 - b^2).
  const double b = 0.1;
  const double s = 0.2;
  const auto t = pair_collision_time({1.0, b}, {-1.0, 0.0}, s);
  ASSERT_TRUE(t.has_value());
  EXPECT_NEAR(*t, 1.0 - std::sqrt(s * s - b * b), 1e-15);
}

TEST(PairCollisionTime, TouchingAndApproachingCollidesNow) {
  EXPECT_EQ(pair_collision_time({0.2, 0.0}, {-1.0, 0.0}, 0.2), 0.0);
  // Overlapping by round-off and approaching: now; receding: never.
  EXPECT_EQ(pair_collision_time({0.2 - 1e-17, 0.0}, {-1.0, 0.0}, 0.2), 0.0);
  EXPECT_FALSE(pair_collision_time({0.2 - 1e-17, 0.0}, {1.0, 0.0}, 0.2).has_value());
}

TEST(PairCollisionTime, AnApproachBelowRoundOffIsNone) {
  // Touching, sliding past at 1 m/s with a normal approach of 1e-16 m/s (after e = 0).
  EXPECT_FALSE(pair_collision_time({0.2, 0.0}, {-1e-16, 1.0}, 0.2).has_value());
  // Apart, however slow the approach, they meet.
  EXPECT_TRUE(pair_collision_time({0.3, 0.0}, {-1e-16, 1e-17}, 0.2).has_value());
  EXPECT_EQ(pair_collision_time({0.2, 0.0}, {-1e-9, 1.0}, 0.2), 0.0);
  // Moving together at 0.03 m/s, closing at 6e-19 m/s: below the rounding of their velocities.
  EXPECT_FALSE(pair_collision_time({0.2, 0.0}, {-6e-19, 0.0}, 0.2, 0.06).has_value());
  EXPECT_EQ(pair_collision_time({0.2, 0.0}, {-6e-19, 0.0}, 0.2), 0.0);
}

TEST(PairCollisionTime, TinyGapsKeepTheirRelativeAccuracy) {
  // A gap of 1e-12 m at a contact distance of 1e-3 m. The input r = s + gap is itself rounded
  // to 2e-19 m (2e-7 of the gap), so that is the accuracy to ask for. Exact: gap / speed.
  const double s = 1e-3;
  const double gap = 1e-12;
  const auto t = pair_collision_time({s + gap, 0.0}, {-1.0, 0.0}, s);
  ASSERT_TRUE(t.has_value());
  EXPECT_NEAR(*t, gap, 1e-6 * gap);
}

TEST(PairCollisionTime, FarApproachesAgreeWithTheRootInExtendedPrecision) {
  // Where b^2 >> v^2 (r^2 - s^2) fails, i.e. fast approaches from far away, the textbook
  // (-b - sqrt(b^2 - v^2 c)) / v^2 cancels; the form used matches a long double evaluation.
  for (const double distance : {0.01, 0.1, 1.0}) {
    const Vec2 r{distance, 1e-4};
    const Vec2 v{-1000.0, 0.0};
    const double s = 2e-4;
    const long double b = static_cast<long double>(dot(r, v));
    const long double c =
        static_cast<long double>(norm_squared(r)) - static_cast<long double>(s) * s;
    const long double v2 = static_cast<long double>(norm_squared(v));
    const long double exact = (-b - std::sqrt(b * b - v2 * c)) / v2;
    const auto t = pair_collision_time(r, v, s);
    ASSERT_TRUE(t.has_value());
    EXPECT_NEAR(*t, static_cast<double>(exact), 1e-13 * static_cast<double>(exact)) << distance;
  }
}

TEST(PlaneContactTime, DiskReachesAWallAtItsRadius) {
  EXPECT_DOUBLE_EQ(*plane_contact_time(1.0, 2.0, 0.2), 0.4);
  EXPECT_EQ(plane_contact_time(0.2, 2.0, 0.2), 0.0);
  EXPECT_FALSE(plane_contact_time(1.0, -2.0, 0.2).has_value());
  EXPECT_FALSE(plane_contact_time(1.0, 0.0, 0.2).has_value());
}

}  // namespace
}  // namespace riser
