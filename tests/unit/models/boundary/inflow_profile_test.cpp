// Inflow velocity along a velocity inlet (sim/models/boundary/inflow_profile.cpp).

#include "sim/models/boundary/inflow_profile.hpp"

#include <gtest/gtest.h>

namespace riser {
namespace {

Boundary profile(std::vector<ProfilePoint> points) {
  Boundary inlet;
  inlet.kind = BoundaryKind::velocity_inlet;
  inlet.inflow_profile = std::move(points);
  return inlet;
}

TEST(InflowProfile, UniformInletIsTheSameEverywhere) {
  Boundary inlet;
  inlet.kind = BoundaryKind::velocity_inlet;
  inlet.inflow_velocity_m_s = 6.5;
  EXPECT_EQ(inflow_velocity_at(inlet, 0.01), 6.5);
  EXPECT_DOUBLE_EQ(inflow_volume_rate(inlet, 0.07), 6.5 * 0.07);
}

TEST(InflowProfile, InterpolatesLinearlyAndHoldsItsEnds) {
  const Boundary inlet = profile({{0.01, 2.0}, {0.03, 4.0}});
  EXPECT_DOUBLE_EQ(inflow_velocity_at(inlet, 0.02), 3.0);
  EXPECT_EQ(inflow_velocity_at(inlet, 0.0), 2.0);
  EXPECT_EQ(inflow_velocity_at(inlet, 0.05), 4.0);
}

TEST(InflowProfile, VolumeRateIntegratesThePiecewiseLinearProfile) {
  // Constant 2 on [0, 0.01], ramp to 4 on [0.01, 0.03], constant 4 on [0.03, 0.05]:
  // 0.02 + 0.06 + 0.08 = 0.16 m^2/s.
  EXPECT_NEAR(inflow_volume_rate(profile({{0.01, 2.0}, {0.03, 4.0}}), 0.05), 0.16, 1e-15);
}

TEST(InflowProfile, ParabolicProfileGivesTwoThirdsOfThePeakLessTheTrapezoidError) {
  // u(s) = 4 U s (L - s) / L^2 has mean 2U/3 (plane Poiseuille). Sampled at 201 points and
  // integrated by trapezoids, the integral falls short by L h^2 |u''| / 12 = 2 U h^2 / (3 L)
  // exactly, since u'' = -8 U / L^2 is constant.
  const double length = 0.1;
  const double peak = 1.5;
  std::vector<ProfilePoint> points;
  for (int i = 0; i <= 200; ++i) {
    const double s = length * i / 200.0;
    points.push_back({s, 4.0 * peak * s * (length - s) / (length * length)});
  }
  const double h = length / 200.0;
  const double trapezoid_error = 2.0 * peak * h * h / (3.0 * length);
  EXPECT_NEAR(inflow_volume_rate(profile(points), length),
              2.0 / 3.0 * peak * length - trapezoid_error, 1e-15);
}

}  // namespace
}  // namespace riser
