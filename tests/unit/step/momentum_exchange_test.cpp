// The drag ledger (sim/step/momentum_exchange.cpp, paper eqs 20-21): whatever velocity the gas
// solve ends with, the drag impulse on the particles and the force impulse on the gas cancel to
// round-off (Newton's third law), including particles that left during the step; the slab depth
// of eq 21 is, on each face, the mean diameter of its particles weighted by their spreading
// weights (docs/paper.md, eq 21).

#include "sim/step/momentum_exchange.hpp"

#include <gtest/gtest.h>

#include "sim/core/rng.hpp"

namespace riser {
namespace {

TEST(MomentumExchange, ImpulsesCancelForAnyFinalGasVelocity) {
  // The paper's riser: the interpolation of particles near the walls and the inlet reads the
  // sides' values, which the ledger holds fixed over the step.
  const StaggeredGrid grid(22, 44, 0.07, 0.378);
  Boundaries sides;
  sides.bottom.kind = BoundaryKind::velocity_inlet;
  sides.bottom.inflow_velocity_m_s = 6.5;
  sides.top.kind = BoundaryKind::outlet;
  sides.right.wall_tangential_velocity_m_s = 0.5;
  const FaceInterpolation faces(grid, sides);
  Rng rng(9, 0);
  GasState stage_one{grid.u_field(), grid.v_field(), grid.cell_field(), grid.cell_field(1.0),
                     grid.cell_field(1.0)};
  for (double& u : stage_one.u.values())
    u = rng.uniform(-2.0, 2.0);
  for (double& v : stage_one.v.values())
    v = rng.uniform(0.0, 9.0);
  ParticleStore store;
  DragLedger ledger;
  for (int k = 0; k < 2000; ++k) {
    NewParticle p;
    // Half of them within a cell of a side.
    p.position = k % 2 ? Vec2{rng.uniform(0.0, 0.07), rng.uniform(0.0, 0.378)}
                       : Vec2{k % 4 ? rng.uniform(0.0, 3e-3) : rng.uniform(0.067, 0.07),
                              rng.uniform(0.0, 0.378)};
    p.radius = k % 3 ? 0.35e-3 : 0.6e-3;  // two diameters: the face depth is a mixture
    p.density = 2650.0;
    const std::size_t i = store.add(p);
    const auto u_w = faces.u_weights(p.position.x, p.position.y);
    const auto v_w = faces.v_weights(p.position.x, p.position.y);
    ledger.place(store.id[i], u_w, v_w, store.mass_of(i), 2 * p.radius);
    ledger.set_drag(ledger.size() - 1, rng.uniform(0.0, 1.0),
                    {rng.uniform(-1, 1), rng.uniform(-1, 1)},
                    {interpolate(stage_one.u, u_w), interpolate(stage_one.v, v_w)},
                    {side_part(stage_one.u, u_w), side_part(stage_one.v, v_w)});
  }
  // Every fifth particle leaves in the step.
  for (std::size_t i = 0; i < store.size(); i += 5)
    store.removed[i] = 1;
  store.compact();
  match_survivors(ledger, store);
  std::size_t left = 0;
  for (const std::int64_t s : ledger.survivor)
    left += s < 0 ? 1 : 0;
  EXPECT_EQ(left, 400U);

  const double dt = 5e-5;
  MomentumSources sources;
  FaceDepths depths;
  compute_slab_depths(ledger, grid, depths);
  assemble_momentum_sources(ledger, grid, dt, depths, sources);
  GasState gas = stage_one;
  for (double& u : gas.u.values())
    u = rng.uniform(-2.0, 2.0);
  for (double& v : gas.v.values())
    v = rng.uniform(0.0, 9.0);
  const ExchangeReport report = reconcile_drag(ledger, store, gas, sources, depths, dt);
  EXPECT_GT(norm(report.particle_impulse), 0.0);
  EXPECT_LT(report.relative_imbalance, 1e-13);
}

TEST(MomentumExchange, TheSlabDepthIsTheWeightedMeanDiameterOnEachFace) {
  const StaggeredGrid grid(4, 4, 0.04, 0.04);
  const FaceInterpolation faces(grid, Boundaries{});
  const Vec2 a{0.013, 0.017};
  const Vec2 b{0.016, 0.012};  // shares faces with a
  const double d_a = 0.7e-3;
  const double d_b = 1.3e-3;
  DragLedger ledger;
  ledger.place(1, faces.u_weights(a.x, a.y), faces.v_weights(a.x, a.y), 1e-6, d_a);
  ledger.place(2, faces.u_weights(b.x, b.y), faces.v_weights(b.x, b.y), 1e-6, d_b);
  FaceDepths depths;
  compute_slab_depths(ledger, grid, depths);
  UFaceField expected_sum = grid.u_field();
  UFaceField expected_weight = grid.u_field();
  for (std::size_t k = 0; k < 2; ++k) {
    for (std::size_t corner = 0; corner < 4; ++corner) {
      expected_sum[ledger.u_weights[k].face[corner]] +=
          ledger.u_weights[k].spread[corner] * ledger.diameter[k];
      expected_weight[ledger.u_weights[k].face[corner]] += ledger.u_weights[k].spread[corner];
    }
  }
  int mixed = 0;
  for (std::size_t f = 0; f < depths.u.size(); ++f) {
    const double w = expected_weight.values()[f];
    const double depth = depths.u.values()[f];
    if (w == 0.0) {
      EXPECT_EQ(depth, 0.0) << "face " << f << " has no particle";
      continue;
    }
    EXPECT_NEAR(depth, expected_sum.values()[f] / w, 1e-18) << "face " << f;
    EXPECT_GE(depth, d_a * (1 - 1e-12));
    EXPECT_LE(depth, d_b * (1 + 1e-12));
    if (depth > d_a * 1.001 && depth < d_b * 0.999) ++mixed;
  }
  EXPECT_GT(mixed, 0) << "the two particles share a face, whose depth lies between theirs";
  for (std::size_t f = 0; f < depths.v.size(); ++f) {
    if (depths.v_weight.values()[f] == 0.0) {
      EXPECT_EQ(depths.v.values()[f], 0.0);
    }
  }
}

}  // namespace
}  // namespace riser
