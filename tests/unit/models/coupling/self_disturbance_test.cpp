// The particle's own disturbance and the undisturbed gas velocity
// (sim/models/coupling/self_disturbance.hpp). In a uniform stream without viscosity, the steady
// upwind momentum equation of a column of faces (Patankar 1980, ch. 5) is solved by hand: a source
// S_k on face k leaves it at the conductance a = rho eps |u| h, so the upstream face of the block
// takes w_low S / a and the downstream one (w_low + w_up) S / a, and read back with the same
// weights the particle sees (w_low^2 + w_up) S / a. A particle moving through still gas leaves
// its disturbance behind instead: (w_low^2 + w_up^2) S / a with a = rho eps |v| h. Through a
// diagonal stream the block passes on all of the force it takes (steady conservation). The closed
// form of the undisturbed velocity is checked against its own fixed point. All tolerances are
// round-off.

#include "sim/models/coupling/self_disturbance.hpp"

#include <gtest/gtest.h>

namespace riser {
namespace {

constexpr double kRho = 0.32;
constexpr double kDx = 0.07 / 22;
constexpr double kDy = 0.378 / 44;
constexpr double kDepth = 0.7e-3;
constexpr std::array<double, 4> kDepths{kDepth, kDepth, kDepth, kDepth};
constexpr std::array<double, 4> kUncoupled{};

// A point on one lattice line along y (a = 0): `low` of its weight on face 0, the rest on face 2;
// interpolation and spreading alike, as away from the sides.
FaceWeights<VFaceIdx> column(double low) {
  FaceWeights<VFaceIdx> w;
  w.face = {VFaceIdx{0}, VFaceIdx{1}, VFaceIdx{2}, VFaceIdx{3}};
  w.weight = {low, 0.0, 1.0 - low, 0.0};
  w.spread = w.weight;
  return w;
}

// A point between two lattice lines along x, on one line along y (b = 0).
FaceWeights<VFaceIdx> row(double left) {
  FaceWeights<VFaceIdx> w;
  w.face = {VFaceIdx{0}, VFaceIdx{1}, VFaceIdx{2}, VFaceIdx{3}};
  w.weight = {left, 1.0 - left, 0.0, 0.0};
  w.spread = w.weight;
  return w;
}

TEST(DisturbanceConductance, IsTheGasOutflowTheParticlesMotionAndTheViscousConductances) {
  // Against the gas along both axes: all of both speeds count.
  const DisturbanceConductance c =
      disturbance_conductance({-2.0, 6.0}, {1.0, -0.5}, 0.9, kRho, 1e-5, kDx, kDy);
  EXPECT_DOUBLE_EQ(c.across_x, kRho * 0.9 * 2.0 * kDy);
  EXPECT_DOUBLE_EQ(c.across_y, kRho * 0.9 * 6.0 * kDx);
  EXPECT_DOUBLE_EQ(c.diagonal, c.across_x + c.across_y + kRho * 0.9 * (1.0 * kDy + 0.5 * kDx) +
                                   2.0 * 1e-5 * 0.9 * (kDy / kDx + kDx / kDy));
}

TEST(DisturbanceSpeeds, AgainstTheGasBothCountAndWithItOnlyTheirDifference) {
  EXPECT_EQ(disturbance_speeds(6.0, -2.0).carried, 6.0);
  EXPECT_EQ(disturbance_speeds(6.0, -2.0).left_behind, 2.0);
  EXPECT_EQ(disturbance_speeds(0.0, -6.0).carried, 0.0);
  EXPECT_EQ(disturbance_speeds(0.0, -6.0).left_behind, 6.0);
  // With the gas: in the particle's frame the gas passes at 4 m/s and carries it on ...
  EXPECT_EQ(disturbance_speeds(6.0, 2.0).carried, 4.0);
  EXPECT_EQ(disturbance_speeds(6.0, 2.0).left_behind, 0.0);
  // ... or the particle outruns it by 4 m/s.
  EXPECT_EQ(disturbance_speeds(-2.0, -6.0).carried, 0.0);
  EXPECT_EQ(disturbance_speeds(-2.0, -6.0).left_behind, 4.0);
}

TEST(SelfDisturbance, OfAColumnInAStreamIsTheSteadyUpwindSolution) {
  const Vec2 gas{0.0, 6.0};
  const DisturbanceConductance c = disturbance_conductance(gas, {}, 1.0, kRho, 0.0, kDx, kDy);
  const double a = kRho * 6.0 * kDx;
  for (const double low : {0.0, 0.36, 0.5, 1.0}) {
    const double expected = (low * low + (1.0 - low)) / (kDepth * a);
    EXPECT_NEAR(self_disturbance_per_force(column(low), kDepths, kUncoupled, c, gas), expected,
                1e-12 * expected)
        << low;
  }
}

TEST(SelfDisturbance, IsCarriedDownstreamWhicheverWayTheGasFlows) {
  // Against the stream the faces swap their parts: (w_up^2 + w_low) S / a.
  const Vec2 down{0.0, -6.0};
  const DisturbanceConductance c = disturbance_conductance(down, {}, 1.0, kRho, 0.0, kDx, kDy);
  const double a = kRho * 6.0 * kDx;
  const double low = 0.36;
  const double expected = ((1.0 - low) * (1.0 - low) + low) / (kDepth * a);
  EXPECT_NEAR(self_disturbance_per_force(column(low), kDepths, kUncoupled, c, down), expected,
              1e-12 * expected);
  // Across x the same, with the conductance through the control volume's sides, dy high.
  const Vec2 across{3.0, 0.0};
  const DisturbanceConductance cx = disturbance_conductance(across, {}, 1.0, kRho, 0.0, kDx, kDy);
  const double ax = kRho * 3.0 * kDy;
  const double left = 0.7;
  const double expected_x = (left * left + (1.0 - left)) / (kDepth * ax);
  EXPECT_NEAR(self_disturbance_per_force(row(left), kDepths, kUncoupled, cx, across), expected_x,
              1e-12 * expected_x);
}

TEST(SelfDisturbance, OfAParticleMovingThroughStillGasStaysOnTheFacesItLeaves) {
  // Nothing carries the disturbance to the next face; the particle leaves it at rho |v| h:
  // (w_low^2 + w_up^2) S / a.
  const Vec2 still{};
  const DisturbanceConductance c =
      disturbance_conductance(still, {0.0, -6.0}, 1.0, kRho, 0.0, kDx, kDy);
  const double a = kRho * 6.0 * kDx;
  const double low = 0.36;
  const double expected = (low * low + (1.0 - low) * (1.0 - low)) / (kDepth * a);
  EXPECT_NEAR(self_disturbance_per_force(column(low), kDepths, kUncoupled, c, still), expected,
              1e-12 * expected);
}

// A diagonal stream through the block: in the steady state what the particle's force puts in
// leaves through the block's downstream sides, sum_k s_k / D = a_x (d_10 + d_11) + a_y (d_01 +
// d_11), and each face's disturbance (read with a weight of 1 on it alone) follows from its
// upstream neighbours.
TEST(SelfDisturbance, OfADiagonalStreamLeavesTheBlockWithAllTheForce) {
  const Vec2 gas{3.0, 6.0};
  const DisturbanceConductance c = disturbance_conductance(gas, {}, 1.0, kRho, 0.0, kDx, kDy);
  FaceWeights<VFaceIdx> w;
  w.face = {VFaceIdx{0}, VFaceIdx{1}, VFaceIdx{2}, VFaceIdx{3}};
  w.spread = {0.42, 0.18, 0.28, 0.12};
  std::array<double, 4> on_face{};
  for (std::size_t k = 0; k < 4; ++k) {
    w.weight = {};
    w.weight[k] = 1.0;
    on_face[k] = self_disturbance_per_force(w, kDepths, kUncoupled, c, gas);
  }
  const double source = 1.0 / kDepth;
  const double outflow =
      c.across_x * (on_face[1] + on_face[3]) + c.across_y * (on_face[2] + on_face[3]);
  EXPECT_NEAR(outflow, source, 1e-12 * source);
  const double a = c.across_x + c.across_y;
  EXPECT_NEAR(on_face[3] * a, 0.12 / kDepth + c.across_x * on_face[2] + c.across_y * on_face[1],
              1e-12 * source);
}

TEST(OtherParticlesCoupling, IsWhatTheOthersPutOnTheFace) {
  const double beta = 3e-6;
  const double share = 0.4 * beta / kDepth;
  EXPECT_EQ(other_particles_coupling(share, 0.4, beta, kDepth), 0.0) << "alone";
  EXPECT_NEAR(other_particles_coupling(2.0 * share, 0.4, beta, kDepth), share, 1e-12 * share)
      << "beside its twin";
  EXPECT_EQ(other_particles_coupling(0.0, 0.0, beta, 0.0), 0.0) << "a face without particles";
}

TEST(SelfDisturbance, FallsWithTheOtherParticlesCouplingAndTheSlabDepth) {
  const Vec2 gas{0.0, 6.0};
  const DisturbanceConductance c = disturbance_conductance(gas, {}, 1.0, kRho, 0.0, kDx, kDy);
  const double a = kRho * 6.0 * kDx;
  const double others = 3.0 * a;
  const std::array<double, 4> coupled{others, others, others, others};
  // All of it on one face, which nothing flows into: S / (a + others).
  const double expected = 1.0 / (kDepth * (a + others));
  EXPECT_NEAR(self_disturbance_per_force(column(1.0), kDepths, coupled, c, gas), expected,
              1e-12 * expected);
  const std::array<double, 4> deeper{2 * kDepth, 2 * kDepth, 2 * kDepth, 2 * kDepth};
  EXPECT_NEAR(self_disturbance_per_force(column(0.36), deeper, kUncoupled, c, gas),
              0.5 * self_disturbance_per_force(column(0.36), kDepths, kUncoupled, c, gas),
              1e-12 / (kDepth * a));
}

TEST(UndisturbedVelocity, IsTheFixedPointOfTheSeenVelocityPlusTheOwnDisturbance) {
  const double beta = 2e-6;           // N/(m/s)
  const double offset = -beta * 0.5;  // the particle moves at 0.5 m/s
  for (const double per_force : {0.0, 1e4, 1e5, 2.4e5}) {
    const UndisturbedVelocity u = undisturbed_velocity(6.0, per_force, beta, offset);
    EXPECT_FALSE(u.limited);
    EXPECT_NEAR(u.value_m_s, 6.0 + per_force * (beta * u.value_m_s + offset), 1e-12);
  }
}

TEST(UndisturbedVelocity, IsHeldAtTwiceTheSlipSeenWhereTheEstimateFails) {
  const double beta = 2e-6;
  const double particle = 0.5;
  const UndisturbedVelocity u = undisturbed_velocity(6.0, 1e6, beta, -beta * particle);
  EXPECT_TRUE(u.limited);
  EXPECT_NEAR(u.value_m_s - particle, 2.0 * (6.0 - particle), 1e-12);
}

}  // namespace
}  // namespace riser
